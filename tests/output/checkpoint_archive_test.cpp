// The checkpoint archive (protocol/output/checkpoint_archive.hpp): what a
// restart reads back is what was saved, bit for bit, and a checkpoint that
// is missing, torn or of another layout is refused with its file and key.
#include "protocol/output/checkpoint_archive.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <limits>

#include "protocol/output/history_table.hpp"
#include "protocol/output/snapshot_series.hpp"
#include "temp_dir.hpp"

namespace awj::protocol::output {
namespace {

using testing::TempDir;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Values a careless format would change: signed zero, a NaN's payload, the
// smallest subnormal, the extremes, a decimal that does not round-trip in %g.
std::vector<double> awkward_doubles() {
  double payload_nan;
  const std::uint64_t bits = 0x7ff8000000000123ull;
  std::memcpy(&payload_nan, &bits, sizeof bits);
  return {-0.0, payload_nan, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
          -std::numeric_limits<double>::infinity(), 0.1 + 0.2, 1.0 / 3.0};
}

TEST(CheckpointArchive, EveryTypeReadsBackBitForBit) {
  TempDir dir;
  const std::string path = dir.file("a.h5");
  const std::vector<double> d = awkward_doubles();
  const std::vector<std::int64_t> i64 = {std::numeric_limits<std::int64_t>::min(), -1, 0,
                                         std::numeric_limits<std::int64_t>::max()};
  const std::vector<std::int32_t> i32 = {std::numeric_limits<std::int32_t>::min(), 7};
  const std::vector<std::uint8_t> u8 = {0, 1, 255};
  const std::string text("two\nlines\0and a null", 20);
  {
    CheckpointWriter w(path);
    w.put("d", d);
    w.put("i64", i64);
    w.put("i32", i32);
    w.put("u8", u8);
    w.put("empty", std::vector<double>{});
    w.put_value("one", d[1]);
    w.put_count("n", -42);
    w.put_text("text", text);
    w.commit();
  }
  const CheckpointReader r(path);
  EXPECT_TRUE(same_bits(r.doubles("d"), d));
  EXPECT_EQ(r.int64s("i64"), i64);
  EXPECT_EQ(r.int32s("i32"), i32);
  EXPECT_EQ(r.bytes("u8"), u8);
  EXPECT_TRUE(r.doubles("empty").empty());
  EXPECT_TRUE(same_bits({r.value("one")}, {d[1]}));
  EXPECT_EQ(r.count("n"), -42);
  EXPECT_EQ(r.text("text"), text);
  EXPECT_TRUE(r.has("d"));
  EXPECT_FALSE(r.has("nothing"));
}

TEST(CheckpointArchive, AMissingKeyOrAnotherTypeIsRefusedNamingTheFileAndKey) {
  TempDir dir;
  const std::string path = dir.file("a.h5");
  {
    CheckpointWriter w(path);
    w.put_count("n", 3);
    w.put("x", std::vector<double>{1, 2});
    w.commit();
  }
  const CheckpointReader r(path);
  const auto message_of = [](auto&& read) {
    try {
      read();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = message_of([&] { r.doubles("particles.x"); });
  EXPECT_NE(missing.find(path), std::string::npos) << missing;
  EXPECT_NE(missing.find("particles.x"), std::string::npos) << missing;
  EXPECT_NE(message_of([&] { r.doubles("n"); }).find("another type"), std::string::npos);
  EXPECT_NE(message_of([&] { r.value("x"); }).find("not one"), std::string::npos);
  std::vector<double> three(3);
  EXPECT_NE(message_of([&] { r.read_into("x", three); }).find("another case"), std::string::npos);
  EXPECT_THROW(CheckpointReader(dir.file("none.h5")), std::runtime_error);
}

TEST(CheckpointArchive, AWriterThatDoesNotCommitLeavesThePreviousCheckpointAndNoTemporary) {
  TempDir dir;
  const std::string path = dir.file("a.h5");
  {
    CheckpointWriter w(path);
    w.put_count("window", 1);
    w.commit();
  }
  {
    CheckpointWriter w(path);  // a process killed while writing the next one
    w.put_count("window", 2);
  }
  EXPECT_EQ(CheckpointReader(path).count("window"), 1);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"a.h5"});
}

TEST(CheckpointArchive, AKeyWrittenTwiceOrHoldingASlashIsRefused) {
  TempDir dir;
  CheckpointWriter w(dir.file("a.h5"));
  w.put_count("n", 1);
  EXPECT_THROW(w.put_count("n", 2), std::invalid_argument);
  EXPECT_THROW(w.put_count("a/b", 2), std::invalid_argument);
  EXPECT_THROW(w.put_count("", 2), std::invalid_argument);
}

// A model with one member of each kind a solver holds.
struct Model {
  std::vector<double> x;
  std::vector<int> cell;
  std::vector<unsigned char> flag;
  std::vector<float> f;
  double time = 0;
  long long steps = 0;
  bool started = false;
  std::string name;
  enum class Phase { idle, running } phase = Phase::idle;
  template <class Visitor>
  void visit_state(Visitor& v) {
    v.array("x", x);
    v.array("cell", cell);
    v.array("flag", flag);
    v.array("f", f);
    v.scalar("time", time);
    auto inner = v.nested("inner");
    inner.scalar("steps", steps);
    inner.scalar("started", started);
    inner.scalar("phase", phase);
    v.text("name", name);
  }
};

TEST(CheckpointArchive, OneVisitStateSavesAndRestoresEveryMember) {
  TempDir dir;
  Model saved{awkward_doubles(), {-3, 0, 1 << 30}, {0, 200}, {1.5f, -0.25f}, 1e-300, 1ll << 40, true, "jet",
              Model::Phase::running};
  {
    CheckpointWriter w(dir.file("m.h5"));
    CheckpointSaver s(w, "model.");
    saved.visit_state(s);
    w.commit();
  }
  const CheckpointReader r(dir.file("m.h5"));
  EXPECT_TRUE(r.has("model.inner.steps"));
  Model restored;
  CheckpointLoader l(r, "model.");
  restored.visit_state(l);
  EXPECT_TRUE(same_bits(restored.x, saved.x));
  EXPECT_EQ(restored.cell, saved.cell);
  EXPECT_EQ(restored.flag, saved.flag);
  EXPECT_EQ(restored.f, saved.f);
  EXPECT_EQ(restored.time, saved.time);
  EXPECT_EQ(restored.steps, saved.steps);
  EXPECT_EQ(restored.started, saved.started);
  EXPECT_EQ(restored.phase, saved.phase);
  EXPECT_EQ(restored.name, saved.name);
}

TEST(CheckpointArchive, AHistoryTableRestoresItsRowsAndRefusesOtherColumns) {
  TempDir dir;
  HistoryTable table(dir.file("h.h5"), {"time", "force"});
  table.append(std::vector<double>{0.0, 1.0 / 3.0});
  table.append(std::vector<double>{1e-7, -0.0});
  {
    CheckpointWriter w(dir.file("c.h5"));
    table.save(w, "history");
    w.commit();
  }
  const CheckpointReader r(dir.file("c.h5"));
  HistoryTable restored(dir.file("h2.h5"), {"time", "force"});
  restored.append(std::vector<double>{9.0, 9.0});  // what a restarted process may hold already
  restored.restore(r, "history");
  ASSERT_EQ(restored.rows(), 2u);
  for (std::size_t c = 0; c < 2; ++c) EXPECT_TRUE(same_bits(restored.column(c), table.column(c)));
  HistoryTable other(dir.file("h3.h5"), {"time", "pressure"});
  EXPECT_THROW(other.restore(r, "history"), std::runtime_error);
}

TEST(CheckpointArchive, ASnapshotSeriesRestoredGoesOnNumberingAfterItsSavedSnapshots) {
  TempDir dir;
  const double x[] = {0.0}, y[] = {0.0}, z[] = {0.0};
  SnapshotSeries series(dir.str(), "p", Topology::Points);
  series.write(0.0, x, y, z, 1, nullptr, 0, {});
  series.write(1.0, x, y, z, 1, nullptr, 0, {});
  {
    CheckpointWriter w(dir.file("c.h5"));
    series.save(w, "series");
    w.commit();
  }
  series.write(2.0, x, y, z, 1, nullptr, 0, {});  // written after the checkpoint, then killed
  SnapshotSeries restarted(dir.str(), "p", Topology::Points);
  restarted.write(0.0, x, y, z, 1, nullptr, 0, {});  // what configure() writes again
  restarted.restore(CheckpointReader(dir.file("c.h5")), "series");
  EXPECT_EQ(restarted.count(), 2u);
  restarted.write(2.0, x, y, z, 1, nullptr, 0, {});
  SnapshotSeries uninterrupted(dir.str() + "/u", "p", Topology::Points);
  for (double t : {0.0, 1.0, 2.0}) uninterrupted.write(t, x, y, z, 1, nullptr, 0, {});
  EXPECT_EQ(testing::read_text(restarted.xdmf_path()), testing::read_text(uninterrupted.xdmf_path()));
}

}  // namespace
}  // namespace awj::protocol::output
