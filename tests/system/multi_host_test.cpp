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
#include "same_results.hpp"
#include "three_host_run.hpp"

namespace awj::system_test {
namespace {

constexpr int kOneHostPort = 25510, kThreeHostPort = 25511;
// jet_on_plate shortened to 4 us: the jet strikes the plate after 1 us.
const char* kEndTime = "4e-6";

std::string shortened_case() {
  return std::regex_replace(read_text(source_path("cases/jet_on_plate.textproto")),
                            std::regex("^end_time: .*$", std::regex::multiline), std::string("end_time: ") + kEndTime);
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
