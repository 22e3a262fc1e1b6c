// A solver's network cable pulled mid-run (its interface set down, its
// process alive): every process exits non-zero within 10 s, the coupler and
// the other solver naming the lost participant, the cut-off solver naming the
// coupler it lost, each saying the connection was lost (docs/protocol.md,
// "Transport": heartbeats of 1 s, a peer silent for 5 of them is lost), and
// every HDF5 snapshot the solvers wrote opens.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <regex>
#include <thread>

#include "run_support.hpp"
#include "three_host_run.hpp"

namespace awj::system_test {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kStopWithinSeconds = 10.0;
// Cut once the coupler reports this simulated time (about 60 of the case's
// windows, a fraction of its 32 us), so the run is well under way.
constexpr double kCutAtTime = 2e-6;

struct Cut {
  Host host;
  const char* name;  // the participant's name, as the messages give it
  const char* role;
  int port;
};

double simulated_time(const std::string& progress_file) {
  std::smatch m;
  std::string text;
  try {
    text = read_text(progress_file);
  } catch (const std::exception&) {
    return 0;  // not written yet
  }
  static const std::regex re("t = ([-+0-9.eE]+) s");
  return std::regex_search(text, m, re) ? std::stod(m[1].str()) : 0;
}

// The test's name says which cable; gtest would print the bytes.
void PrintTo(const Cut& c, std::ostream* os) { *os << c.name << "'s cable"; }

class LinkCut : public ::testing::TestWithParam<Cut> {};

TEST_P(LinkCut, EveryProcessStopsWithinTenSecondsNamingTheLostPeer) {
  if (const std::string why = IsolatedHosts::unavailable(); !why.empty()) GTEST_SKIP() << why;
  const Cut cut = GetParam();
  ThreeHostRun spread(std::string("link_cut_") + cut.name,
                      read_text(source_path("cases/jet_on_plate.textproto")), cut.port);
  HostProcess* processes[] = {spread.coupler.get(), spread.sph.get(), spread.fem.get()};
  const char* names[] = {"coupler", "sph_solver", "fem_solver"};

  const auto start = Clock::now();
  while (simulated_time(spread.folder_of_coupler + "/progress.txt") < kCutAtTime) {
    ASSERT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 120) << "the run never got going";
    for (HostProcess* p : processes) ASSERT_FALSE(p->exit_code()) << "ended before the cut:\n" << p->log();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  spread.network.cut(cut.host);
  const auto cut_at = Clock::now();

  double took[3] = {-1, -1, -1};
  while (std::chrono::duration<double>(Clock::now() - cut_at).count() < 3 * kStopWithinSeconds) {
    bool all = true;
    for (int i = 0; i < 3; ++i) {
      if (took[i] < 0 && processes[i]->exit_code()) took[i] = std::chrono::duration<double>(Clock::now() - cut_at).count();
      all = all && took[i] >= 0;
    }
    if (all) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (int i = 0; i < 3; ++i) {
    std::cout << names[i] << " exited " << took[i] << " s after the cut\n";
    ASSERT_GE(took[i], 0) << names[i] << " still runs " << 3 * kStopWithinSeconds << " s after the cut";
    EXPECT_LT(took[i], kStopWithinSeconds) << names[i];
    const int rc = *processes[i]->exit_code();
    EXPECT_TRUE(rc > 0 && rc < 128) << names[i] << " exit " << rc << " (an error exit, not a signal)";
  }

  const std::string lost = std::string("lost participant '") + cut.name + "' (" + cut.role + ")";
  const std::string coupler_log = spread.coupler->log();
  EXPECT_NE(coupler_log.find(lost + ": its connection was lost"), std::string::npos) << coupler_log;
  HostProcess* cut_off = cut.host == Host::sph ? spread.sph.get() : spread.fem.get();
  HostProcess* other = cut.host == Host::sph ? spread.fem.get() : spread.sph.get();
  const std::string endpoint = cut.host == Host::sph ? spread.sph_endpoint : spread.fem_endpoint;
  EXPECT_NE(cut_off->log().find("lost the connection to the coupler at " + endpoint), std::string::npos)
      << cut_off->log();
  EXPECT_NE(other->log().find(lost + ": its connection was lost"), std::string::npos) << other->log();

  for (const std::string& folder : {spread.folder_of_sph, spread.folder_of_fem}) {
    const Hdf5Files files = check_hdf5_files(folder);
    EXPECT_TRUE(files.unreadable.empty()) << files.unreadable.front() << " does not open";
    EXPECT_GE(files.count, 1) << "no snapshot in " << folder;
  }
}

INSTANTIATE_TEST_SUITE_P(MultiHost, LinkCut,
                         ::testing::Values(Cut{Host::sph, "sph_solver", "particles", 25512},
                                           Cut{Host::fem, "fem_solver", "surface", 25513}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace awj::system_test
