// Files on disk are always complete: the normal path leaves no temporaries,
// and a writer killed with SIGKILL at an arbitrary moment leaves only files
// that open.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <set>
#include <thread>

#include "protocol/output/atomic_file.hpp"
#include "protocol/output/history_table.hpp"
#include "protocol/output/run_summary.hpp"
#include "protocol/output/snapshot_series.hpp"
#include "temp_dir.hpp"

namespace awj::protocol::output {
namespace {

using testing::read_text;
using testing::TempDir;

bool opens_as_hdf5(const std::string& path) {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &func, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  bool ok = f >= 0;
  if (ok) {
    // Reading a dataset, not just the superblock, proves the file is whole.
    const hid_t d = H5Dopen2(f, "coordinates", H5P_DEFAULT);
    ok = d >= 0;
    if (ok) H5Dclose(d);
    H5Fclose(f);
  }
  H5Eset_auto2(H5E_DEFAULT, func, data);
  return ok;
}

void write_point_snapshots(SnapshotSeries& series, std::size_t n, int count) {
  std::vector<double> x(n), y(n), z(n), v(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<double>(i);
    y[i] = 2.0 * static_cast<double>(i);
    z[i] = -1.0;
  }
  for (int step = 0; count < 0 || step < count; ++step) {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = step + 0.5 * static_cast<double>(i);
    series.write(1e-6 * step, x.data(), y.data(), z.data(), n, nullptr, 0,
                 {{"velocity", v.data(), n, 3, Field::Node}});
  }
}

TEST(CrashSafety, NoTemporaryFilesAreLeftBehind) {
  TempDir dir;
  SnapshotSeries series(dir.str(), "sph", Topology::Points);
  write_point_snapshots(series, 100, 3);
  HistoryTable table(dir.file("history.h5"), {"t", "f"});
  table.append(std::vector<double>{0.0, 1.0});
  table.flush();
  table.flush();
  RunSummary summary;
  summary.set("ok", true);
  summary.write(dir.file("summary.json"));
  summary.write(dir.file("summary.json"));  // replacing an existing file
  atomic_write_text(dir.file("note.txt"), "hello");

  const std::set<std::string> expected = {"sph_000000.h5", "sph_000001.h5", "sph_000002.h5",
                                          "sph.xdmf",      "history.h5",    "history.csv",
                                          "summary.json",  "note.txt"};
  const auto names = dir.names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), expected);
  EXPECT_EQ(read_text(dir.file("note.txt")), "hello");
}

TEST(CrashSafety, FailedWriteLeavesNoTemporaryAndKeepsTheOldFile) {
  TempDir dir;
  const std::string path = dir.file("a.txt");
  atomic_write_text(path, "old");
  EXPECT_THROW(atomic_write(path,
                            [](const std::string& tmp) {
                              atomic_write_text(tmp, "partial");  // leaves a file at tmp ...
                              throw std::runtime_error("writer failed");  // ... then fails
                            }),
               std::runtime_error);
  EXPECT_EQ(read_text(path), "old");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(CrashSafety, KilledWriterNeverLeavesAHalfFile) {
  TempDir dir;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child writes until killed; it must never return into the test runner.
    try {
      SnapshotSeries series(dir.str(), "sph", Topology::Points);
      write_point_snapshots(series, 20000, -1);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited early with status " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  std::size_t snapshots = 0;
  for (const auto& name : dir.names()) {
    if (std::filesystem::path(name).extension() != ".h5") continue;
    ++snapshots;
    EXPECT_TRUE(opens_as_hdf5(dir.file(name))) << name;
  }
  EXPECT_GT(snapshots, 0u) << "the child wrote nothing in 200 ms";

  const std::string xml = read_text(dir.file("sph.xdmf"));
  EXPECT_NE(xml.find("</Xdmf>"), std::string::npos);
  // The index names only snapshots that exist, and at most one fewer than exist.
  const std::regex reference(">(sph_[0-9]{6}\\.h5):/coordinates<");
  std::size_t referenced = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), reference); it != std::sregex_iterator();
       ++it) {
    ++referenced;
    EXPECT_TRUE(std::filesystem::exists(dir.file((*it)[1].str()))) << (*it)[1].str();
  }
  EXPECT_GT(referenced, 0u);
  EXPECT_LE(snapshots - referenced, 1u);
}

}  // namespace
}  // namespace awj::protocol::output
