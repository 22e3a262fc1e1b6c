// A coupled run spread over three hosts (network namespaces, no file shared)
// gives bit for bit the results of the same case on one host through
// run_coupled.sh, and each program writes only into its own folder.
// Reference: the one-host run, same binaries and same threads (kThreads).
// Tolerance: none. Every number the coupler's history and the summaries hold
// must read the same, to the last of its 17 digits; only what a clock
// measured (measured_by_clock) may differ.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <utility>

#include "run_support.hpp"
#include "three_host_run.hpp"

namespace awj::system_test {
namespace {

constexpr int kOneHostPort = 25510, kThreeHostPort = 25511;
// jet_on_plate shortened to 4 us: the jet strikes the plate after 1 us.
const char* kEndTime = "4e-6";

bool measured_by_clock(const std::string& name) {
  return name.ends_with("_s") || name.find("seconds") != std::string::npos || name == "coupling_overhead";
}

std::string shortened_case() {
  return std::regex_replace(read_text(source_path("cases/jet_on_plate.textproto")),
                            std::regex("^end_time: .*$", std::regex::multiline), std::string("end_time: ") + kEndTime);
}

// The cells of a CSV file as written, column by column.
std::map<std::string, std::vector<std::string>> csv_text(const std::string& path) {
  std::stringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream head(line);
  for (std::string n; std::getline(head, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<std::string>> cols;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i) cols[names[i]].push_back(cell);
  }
  return cols;
}

// Every number of a summary JSON as written, after its key, in file order.
std::vector<std::pair<std::string, std::string>> json_number_text(const std::string& path) {
  const std::string text = read_text(path);
  const std::regex entry("\"([A-Za-z0-9_]+)\"\\s*:\\s*(\\[[^\\]\\[{]*\\]|[-+0-9.eE]+)");
  std::vector<std::pair<std::string, std::string>> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    if (!measured_by_clock((*it)[1].str())) out.emplace_back((*it)[1].str(), (*it)[2].str());
  }
  return out;
}

void expect_same_history(const std::string& one_host, const std::string& three_hosts) {
  const auto a = csv_text(one_host), b = csv_text(three_hosts);
  ASSERT_FALSE(a.empty());
  ASSERT_GT(a.at("time").size(), 10u) << "too few windows to compare";
  EXPECT_NE(std::set<std::string>(a.at("force_z").begin(), a.at("force_z").end()).size(), 1u)
      << "no contact force: the comparison would not cover the coupling";
  for (const auto& [name, cells] : a) {
    if (measured_by_clock(name)) continue;
    ASSERT_TRUE(b.count(name)) << name;
    ASSERT_EQ(cells.size(), b.at(name).size()) << name;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      ASSERT_EQ(cells[i], b.at(name)[i]) << "coupler_history.csv column " << name << ", window " << i;
    }
  }
}

void expect_same_numbers(const std::string& one_host, const std::string& three_hosts) {
  const auto a = json_number_text(one_host), b = json_number_text(three_hosts);
  ASSERT_GT(a.size(), 5u) << one_host;
  EXPECT_EQ(a, b) << one_host << " and " << three_hosts;
}

// Every file under `dir` (relative path) must match `own`.
void expect_only(const std::string& dir, const std::string& own) {
  const std::regex re(own);
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    EXPECT_TRUE(std::regex_match(rel, re)) << dir << " holds " << rel << ", which is not its program's";
    ++files;
  }
  EXPECT_GT(files, 0) << dir;
}

TEST(MultiHost, RunOnThreeHostsIsBitIdenticalToOneHostAndEachWritesOnlyItsOwnFolder) {
  if (const std::string why = IsolatedHosts::unavailable(); !why.empty()) GTEST_SKIP() << why;
  const std::string text = shortened_case();

  const std::string one = fresh_out_dir("multi_host/one_host");
  std::ofstream(one + "/case.textproto") << text;
  const std::string threads = "COUPLER_THREADS=" + std::to_string(kThreads.coupler) +
                              " SPH_THREADS=" + std::to_string(kThreads.sph) +
                              " FEM_THREADS=" + std::to_string(kThreads.fem) + " ";
  const Result ref = run(threads + source_path("run_coupled.sh") + " " + one + "/case.textproto --out " + one +
                         " --bind tcp://127.0.0.1:" + std::to_string(kOneHostPort));
  ASSERT_EQ(ref.exit_code, 0) << ref.output;

  ThreeHostRun spread("multi_host/three_hosts", text, kThreeHostPort);
  for (HostProcess* p : {spread.coupler.get(), spread.sph.get(), spread.fem.get()}) {
    const auto rc = p->wait(120);
    ASSERT_EQ(rc, 0) << p->log();
  }

  expect_same_history(one + "/coupler_history.csv", spread.folder_of_coupler + "/coupler_history.csv");
  expect_same_numbers(one + "/coupler_summary.json", spread.folder_of_coupler + "/coupler_summary.json");
  expect_same_numbers(one + "/sph_solver_summary.json", spread.folder_of_sph + "/sph_solver_summary.json");
  expect_same_numbers(one + "/fem_solver_summary.json", spread.folder_of_fem + "/fem_solver_summary.json");

  // The coupler has every summary in its folder, as each solver wrote it in its own.
  using Named = std::pair<std::string, std::string>;
  for (const auto& [name, folder] : {Named{"sph_solver", spread.folder_of_sph}, Named{"fem_solver", spread.folder_of_fem}}) {
    EXPECT_EQ(read_text(spread.folder_of_coupler + "/participants/" + name + "_summary.json"),
              read_text(folder + "/" + name + "_summary.json"))
        << name;
  }
  expect_only(spread.folder_of_coupler,
              R"(coupler.*|progress\.txt|case\.textproto|participants|participants/(sph|fem)_solver_summary\.json)");
  expect_only(spread.folder_of_sph, "sph.*");
  expect_only(spread.folder_of_fem, "fem.*");
}

}  // namespace
}  // namespace awj::system_test
