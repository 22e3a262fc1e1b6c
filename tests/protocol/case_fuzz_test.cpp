// A structure-aware fuzz test of the case reader over every case in cases/
// (and one written here with the optional blocks those leave out):
// every value the case sets, and every scalar field a message it writes
// leaves out, is set to 0, -1, 1e-300, 1e300, nan, +-inf, huge integers and
// a value of the wrong type (strings: a number, an empty and a non-UTF-8
// one), and seeded byte flips and truncations damage the text. Each mutant is refused with a CaseError that names the mutated line,
// or accepted: then what it needs fits this machine and can finish, and no
// number of the completed case is NaN or infinite. No solver runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include <unistd.h>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/text_format.h>

#include "protocol/case_estimate.hpp"
#include "protocol/case_file.hpp"
#include "protocol/case_limits.hpp"
#include "protocol/machine_memory.hpp"

namespace awj::protocol {
namespace {

namespace gp = google::protobuf;
namespace fs = std::filesystem;

struct SourceCase {
  std::string path, text;
};

std::vector<SourceCase> source_cases() {
  std::vector<SourceCase> out;
  for (const auto& entry : fs::directory_iterator(fs::path(AWJ_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".textproto") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    out.push_back({entry.path().string(), text.str()});
  }
  std::sort(out.begin(), out.end(), [](const SourceCase& a, const SourceCase& b) { return a.path < b.path; });
  // The optional blocks and fields no case in cases/ writes: the surface
  // support, the grains' contact damping, the Riemann SPH and Johnson-Cook
  // damage, so that their fields are mutated too.
  // One file per process: ctest runs this suite's tests side by side, and
  // each writes it (a shared name let one truncate it under the other's read).
  const std::string path =
      (fs::temp_directory_path() / ("awj_fuzz_optional_blocks_" + std::to_string(::getpid()) + ".textproto")).string();
  const std::string text = R"(title: "optional_blocks"
end_time: 1e-7
coupling {
  contact { penalty_scale: 0.1 surface_support: true solid_damping_ratio: 0.5 spread_reaction: false }
}
sph {
  water { pressure_cutoff: 0 }
  numerics { alpha: 0.1 beta: 0 density_diffusion: 0.1 scheme: RIEMANN }
  jet { tip { x: 0 y: 0 z: 0.3e-3 } direction { x: 0 y: 0 z: -1 } diameter: 1e-3 length: 1e-3 speed: 300 spacing: 0.1e-3 }
}
fem {
  johnson_cook { regularisation_length: 1e-4 }
  mesh {
    x { min: -1e-3 max: 1e-3 cells: 4 }
    y { min: -1e-3 max: 1e-3 cells: 4 }
    z { min: -1e-3 max: 0 cells: 2 }
  }
}
)";
  std::ofstream(path) << text;
  out.push_back({path, text});
  return out;
}

/// Where a value the case sets stands in its text, and its kind.
struct Site {
  std::size_t begin, end;  // the value's bytes
  int line;                // 1-based
  bool is_string;
  std::string field;
};

std::size_t offset_of(const std::string& text, int line, int column) {
  std::size_t at = 0;
  for (int l = 0; l < line; ++l) at = text.find('\n', at) + 1;
  return at + static_cast<std::size_t>(column);
}

/// A scalar field a message of the text leaves out: where to write it (just
/// inside the message's '{', or at the start for the top level).
struct Hole {
  std::size_t at;
  int line;  // 1-based
  bool is_string;
  std::string field;
};

/// The scalar fields `m` leaves out; `open` is the offset after its '{'.
void collect_holes(const gp::Message& m, std::size_t open, int line, std::vector<Hole>& out) {
  const gp::Descriptor* d = m.GetDescriptor();
  for (int i = 0; i < d->field_count(); ++i) {
    const gp::FieldDescriptor* fd = d->field(i);
    if (fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_MESSAGE || fd->is_repeated()) continue;
    if (m.GetReflection()->HasField(m, fd)) continue;
    out.push_back({open, line, fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_STRING, fd->name()});
  }
}

/// Every scalar the text sets, found from the parser's locations of the
/// field names (the value follows the name and its ':'), and every scalar
/// field left out of a message the text writes.
void collect_sites(const std::string& text, const gp::Message& m, const gp::TextFormat::ParseInfoTree& tree,
                   std::vector<Site>& out, std::vector<Hole>& holes) {
  std::vector<const gp::FieldDescriptor*> fields;
  m.GetReflection()->ListFields(m, &fields);
  for (const gp::FieldDescriptor* fd : fields) {
    const int n = fd->is_repeated() ? m.GetReflection()->FieldSize(m, fd) : 1;
    for (int i = 0; i < n; ++i) {
      const int index = fd->is_repeated() ? i : -1;
      if (fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_MESSAGE) {
        const gp::Message& child =
            fd->is_repeated() ? m.GetReflection()->GetRepeatedMessage(m, fd, i) : m.GetReflection()->GetMessage(m, fd);
        const gp::TextFormat::ParseLocation loc = tree.GetLocation(fd, index);
        const std::size_t open = text.find('{', offset_of(text, loc.line, loc.column)) + 1;
        collect_holes(child, open, loc.line + 1, holes);
        collect_sites(text, child, *tree.GetTreeForNested(fd, index), out, holes);
        continue;
      }
      const gp::TextFormat::ParseLocation loc = tree.GetLocation(fd, index);
      std::size_t at = offset_of(text, loc.line, loc.column);
      EXPECT_EQ(text.compare(at, fd->name().size(), fd->name()), 0) << fd->full_name() << " at line " << loc.line + 1;
      at = text.find(':', at) + 1;
      while (text[at] == ' ') ++at;
      std::size_t end = at;
      const bool is_string = fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_STRING;
      if (is_string) {
        end = text.find('"', at + 1) + 1;  // the cases' strings hold no escaped quotes
      } else {
        while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) && text[end] != '}') ++end;
      }
      out.push_back({at, end, loc.line + 1, is_string, fd->full_name()});
    }
  }
}

struct Places {
  std::vector<Site> sites;
  std::vector<Hole> holes;
};

Places places_of(const std::string& text) {
  cases::Case c;
  gp::TextFormat::ParseInfoTree tree;
  gp::TextFormat::Parser parser;
  parser.WriteLocationsTo(&tree);
  parser.AllowPartialMessage(true);
  EXPECT_TRUE(parser.ParseFromString(text, &c));
  Places out;
  collect_holes(c, 0, 1, out.holes);
  collect_sites(text, c, tree, out.sites, out.holes);
  return out;
}

const std::vector<std::string> kNumberMutants = {"0",   "-1",  "1e-300",      "1e300",      "nan",
                                                 "inf", "-inf", "99999999999", "2147483648", "\"x\""};
const std::vector<std::string> kStringMutants = {"5", "\"\"", "\"\\xff\\xfe\""};

/// The line a refusal names first, and whether the parser (file:line:column)
/// or the checker (file:line: field) gave it; 0 when it names none.
struct Named {
  int line = 0;
  bool by_parser = false;
};
Named named_line(const std::string& message, const std::string& name) {
  Named n;
  if (message.rfind(name + ":", 0) != 0) return n;
  std::size_t at = name.size() + 1, digits = 0;
  while (at + digits < message.size() && std::isdigit(static_cast<unsigned char>(message[at + digits]))) ++digits;
  if (digits == 0) return n;
  n.line = std::stoi(message.substr(at, digits));
  at += digits;
  n.by_parser = at + 1 < message.size() && message[at] == ':' && std::isdigit(static_cast<unsigned char>(message[at + 1]));
  return n;
}

/// Whether the refusal names `line`: as its own line, or as the line of a
/// field it names beside it ("(fem.mesh.x, line 47)").
bool names_line(const std::string& message, const std::string& name, int line) {
  if (named_line(message, name).line == line) return true;
  return std::regex_search(message, std::regex(", line " + std::to_string(line) + "[;)]"));
}

void expect_all_finite(const gp::Message& m, const std::string& where) {
  std::vector<const gp::FieldDescriptor*> fields;
  m.GetReflection()->ListFields(m, &fields);
  for (const gp::FieldDescriptor* fd : fields) {
    const int n = fd->is_repeated() ? m.GetReflection()->FieldSize(m, fd) : 1;
    for (int i = 0; i < n; ++i) {
      if (fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_MESSAGE) {
        expect_all_finite(fd->is_repeated() ? m.GetReflection()->GetRepeatedMessage(m, fd, i)
                                            : m.GetReflection()->GetMessage(m, fd),
                          where);
      } else if (fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_DOUBLE) {
        const double v = fd->is_repeated() ? m.GetReflection()->GetRepeatedDouble(m, fd, i)
                                           : m.GetReflection()->GetDouble(m, fd);
        EXPECT_TRUE(std::isfinite(v)) << where << ": " << fd->full_name() << " = " << v;
      }
    }
  }
}

/// An accepted case needs what this machine has and what a run may take,
/// and holds finite numbers only.
void expect_runnable(const cases::Case& c, const std::string& where) {
  const CaseEstimate e = estimate_case(c);
  EXPECT_LE(e.bytes, machine_memory().bytes) << where;
  EXPECT_LE(std::max({e.sph_steps, e.fem_steps, e.windows}), kMaxSteps) << where;
  EXPECT_LE(e.snapshots, kMaxSnapshots + 1) << where;
  EXPECT_TRUE(std::isfinite(e.bytes)) << where;
  expect_all_finite(c, where);
}

struct Tally {
  int mutants = 0, refused = 0, accepted = 0;
};

/// Reads one mutant: refused naming `line` (or, for damaged text, a line
/// the parser can have reached: at or after the damage), or runnable.
void read_mutant(const std::string& text, const std::string& name, int line, bool damaged, const std::string& what,
                 Tally& tally) {
  ++tally.mutants;
  try {
    const cases::Case c = parse_case(text, name);
    ++tally.accepted;
    expect_runnable(c, what);
  } catch (const CaseError& e) {
    ++tally.refused;
    const std::string m = e.what();
    if (!damaged) {
      EXPECT_TRUE(names_line(m, name, line)) << what << " was refused at another line:\n" << m;
      return;
    }
    // The text before the damage is that of a valid case, so the parser
    // cannot stop there; the checker may refuse any field the damage changed.
    const Named n = named_line(m, name);
    const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
    EXPECT_GE(n.line, n.by_parser ? line : 1) << what << ":\n" << m;
    EXPECT_LE(n.line, lines + 1) << what << ":\n" << m;
  }
}

TEST(CaseFuzz, EveryCaseInCasesIsAcceptedAndFitsThisMachine) {
  const auto cases = source_cases();
  ASSERT_GE(cases.size(), 15u);
  for (const SourceCase& s : cases) {
    try {
      expect_runnable(load_case(s.path), s.path);
    } catch (const CaseError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(CaseFuzz, EveryMutantIsRefusedAtItsLineOrRuns) {
  const auto t0 = std::chrono::steady_clock::now();
  Tally values, added, damage;
  std::uint32_t seed = 20240611;
  for (const SourceCase& s : source_cases()) {
    // Every value the case sets, and every field left out of a message it
    // writes, at each mutant value of its kind.
    const Places places = places_of(s.text);
    for (const Site& site : places.sites) {
      for (const std::string& v : site.is_string ? kStringMutants : kNumberMutants) {
        const std::string text = s.text.substr(0, site.begin) + v + s.text.substr(site.end);
        read_mutant(text, s.path, site.line, false, s.path + ":" + std::to_string(site.line) + " " + site.field + " = " + v,
                    values);
      }
    }
    for (const Hole& hole : places.holes) {
      for (const std::string& v : hole.is_string ? kStringMutants : kNumberMutants) {
        const std::string field = " " + hole.field + ": " + v + (hole.at == 0 ? "\n" : " ");
        const std::string text = s.text.substr(0, hole.at) + field + s.text.substr(hole.at);
        read_mutant(text, s.path, hole.line, false, s.path + ":" + std::to_string(hole.line) + " added" + field, added);
      }
    }
    // Seeded byte flips (one bit each) and truncations; std::mt19937's
    // output is the same on every platform.
    std::mt19937 rng(seed++);
    for (int k = 0; k < 30; ++k) {
      const std::size_t at = rng() % s.text.size();
      std::string text = s.text;
      text[at] = static_cast<char>(text[at] ^ (1 << (rng() % 8)));
      const int line = 1 + static_cast<int>(std::count(s.text.begin(), s.text.begin() + static_cast<long>(at), '\n'));
      read_mutant(text, s.path, line, true, s.path + ": bit flip at byte " + std::to_string(at), damage);
    }
    for (int k = 0; k < 6; ++k) {
      const std::size_t at = rng() % s.text.size();
      const int line = 1 + static_cast<int>(std::count(s.text.begin(), s.text.begin() + static_cast<long>(at), '\n'));
      read_mutant(s.text.substr(0, at), s.path, line, true, s.path + ": cut at byte " + std::to_string(at), damage);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("case fuzz: %d values changed (%d refused, %d accepted), %d fields added (%d refused, %d accepted), "
              "%d texts damaged (%d refused, %d accepted), %.2f s\n",
              values.mutants, values.refused, values.accepted, added.mutants, added.refused, added.accepted,
              damage.mutants, damage.refused, damage.accepted, seconds);
  EXPECT_GE(values.mutants + added.mutants + damage.mutants, 300);
}

}  // namespace
}  // namespace awj::protocol
