// Checkpoint and restart (docs/protocol.md, "Checkpoint and restart"): a
// coupled AWJM run killed (SIGKILL, all three processes) after half its
// windows and restarted with `run_coupled.sh CASE --restart DIR` ends with
// the files of the run that was never interrupted.
// Reference: the uninterrupted run of the same case, same binaries, one
// thread per process (and, where it is reproducible, with the default
// threads). Tolerance: none. Every number of the histories, the
// crater profile and the summaries must read the same to the last of its 17
// digits; only what a clock measured (same_results.hpp) may differ.
// The scene is the suite's AWJM mesh study (abrasive grains, the surface
// support, particle shifting, plasticity and erosion), shortened to 6 us,
// by which the grains have struck and elements eroded.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "protocol/output/checkpoint_archive.hpp"
#include "run_support.hpp"
#include "same_results.hpp"

namespace awj::system_test {
namespace {

// Each test its own ports: CTest runs the tests of this file side by side.
struct Ports {
  int whole, restart;
};
constexpr Ports kOneThreadPorts{25520, 25521}, kDefaultThreadsPorts{25522, 25523};
constexpr int kRefusedPort = 25524;
const char* kOneThread = "COUPLER_THREADS=1 SPH_THREADS=1 FEM_THREADS=1 ";

// The mesh study to 6 us, with a checkpoint every 50 windows (of about 8 ns).
std::string restart_case() {
  std::string text = std::regex_replace(read_text(source_path("cases/awjm_mesh_study.textproto")),
                                        std::regex("^end_time: .*$", std::regex::multiline), "end_time: 6e-6");
  text = std::regex_replace(text, std::regex("^output_interval: .*$", std::regex::multiline), "output_interval: 1e-6");
  return std::regex_replace(text, std::regex("^coupling \\{$", std::regex::multiline),
                            "coupling {\n  checkpoint { every_windows: 50 }");
}

std::string write_case(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/case.textproto";
  std::ofstream(path) << text;
  return path;
}

// The percentage of the run done, from the coupler's progress line; -1 before it writes one.
double percent_done(const std::string& out) {
  std::ifstream in(out + "/progress.txt");
  std::string line;
  std::getline(in, line);
  std::smatch m;
  if (!std::regex_search(line, m, std::regex("s\\s+([0-9.]+) %"))) return -1;
  return std::stod(m[1].str());
}

// The window of the coupler's last checkpoint in out, -1 while there is none.
long long checkpoint_window(const std::string& out) {
  const std::string path = out + "/checkpoint/coupler.h5";
  if (!std::filesystem::exists(path)) return -1;
  return protocol::output::CheckpointReader(path).count("coupler.window");
}

// The windows in the coupler's history on disk.
long long history_rows(const std::string& out) {
  std::ifstream in(out + "/coupler_history.csv");
  long long lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines - 1;
}

// Starts run_coupled.sh in the background and SIGKILLs it and the three
// programs once the run is past `percent` and its history on disk holds
// windows after its last checkpoint (which the restart must take back).
void run_and_kill(const std::string& case_file, const std::string& out, double percent, int port) {
  const Result started = run(std::string(kOneThread) + "setsid " + source_path("run_coupled.sh") + " " + case_file +
                              " --out " + out + " --bind tcp://127.0.0.1:" + std::to_string(port) + " > " +
                             out + "/first_part.log 2>&1 & echo $! > " + out + "/script.pid");
  ASSERT_EQ(started.exit_code, 0) << started.output;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (true) {
    if (percent_done(out) >= percent) {
      const long long window = checkpoint_window(out);
      if (window >= 0 && history_rows(out) > window + 1) break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the run did not get past " << percent << " %: "
                                                          << read_text(out + "/first_part.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Every process of the run at once, as a crash or a lost machine would.
  const pid_t script = std::stoi(read_text(out + "/script.pid"));
  ASSERT_EQ(::kill(-script, SIGKILL), 0) << "the run's process group";
  for (int i = 0; i < 100 && ::kill(-script, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

// The case run uninterrupted into a fresh folder `name`.
std::string run_whole(const std::string& threads, const std::string& name, int port) {
  const std::string dir = fresh_out_dir(name);
  const Result whole = run(threads + source_path("run_coupled.sh") + " " + write_case(dir, restart_case()) +
                           " --out " + dir + " --bind tcp://127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  return dir;
}

// The case killed past half its windows and restarted, in a fresh folder `name`.
std::string run_killed_and_restarted(const std::string& threads, const std::string& name, int port) {
  const std::string out = fresh_out_dir(name);
  const std::string case_file = write_case(out, restart_case());
  run_and_kill(case_file, out, 50, port);
  EXPECT_FALSE(std::filesystem::exists(out + "/coupler_summary.json")) << "the run ended before it was killed";
  std::printf("killed with %lld windows in the history on disk, the last checkpoint after window %lld\n",
              history_rows(out), checkpoint_window(out));
  const Result resumed = run(threads + source_path("run_coupled.sh") + " " + case_file + " --restart " + out +
                             " --bind tcp://127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(read_text(out + "/coupler.log").find("restarting after window"), std::string::npos);
  return out;
}

// Every file the two runs wrote that a user reads, as written.
void expect_same_files(const std::string& ref, const std::string& out) {
  expect_same_history(ref + "/coupler_history.csv", out + "/coupler_history.csv");
  expect_same_table(ref + "/fem_solver_history.csv", out + "/fem_solver_history.csv");
  expect_same_table(ref + "/sph_history.csv", out + "/sph_history.csv");
  for (const char* text : {"fem_crater_profile.csv", "sph_impacts.csv", "sph.xdmf", "fem.xdmf"})
    EXPECT_EQ(read_text(ref + "/" + text), read_text(out + "/" + text)) << text;
  for (const char* summary : {"coupler_summary.json", "sph_solver_summary.json", "fem_solver_summary.json"})
    expect_same_numbers(ref + "/" + summary, out + "/" + summary);
  // The last snapshot of each solver, its points and a field, value for value.
  for (const auto& [prefix, field] : {std::pair{"sph", "pressure"}, std::pair{"fem", "von_mises"}}) {
    const std::vector<Snapshot> a = read_snapshots(ref, prefix, {field}), b = read_snapshots(out, prefix, {field});
    ASSERT_FALSE(a.empty()) << prefix;
    ASSERT_EQ(a.size(), b.size()) << prefix;
    EXPECT_EQ(a.back().time, b.back().time) << prefix;
    EXPECT_EQ(a.back().xyz, b.back().xyz) << prefix;
    EXPECT_EQ(a.back().field.at(field), b.back().field.at(field)) << prefix << " " << field;
  }
  const Hdf5Files files = check_hdf5_files(out);
  EXPECT_TRUE(files.unreadable.empty()) << files.unreadable.front();
}

TEST(Restart, ARunKilledAfterHalfItsWindowsAndRestartedFromItsCheckpointEndsBitIdenticalToTheUninterruptedRun) {
  const std::string ref = run_whole(kOneThread, "restart/uninterrupted", kOneThreadPorts.whole);
  ASSERT_GT(json_number(ref, "fem_solver_summary.json", "eroded_elements"), 0)
      << "nothing eroded: the comparison would not cover the erosion";
  const std::string out = run_killed_and_restarted(kOneThread, "restart/killed", kOneThreadPorts.restart);
  expect_same_files(ref, out);
}

// With the default threads a run is reproducible where every sum adds in a
// fixed order. On 2 cores it is: the OpenMP reductions combine two partial
// sums, which IEEE addition gives alike in either order. With more threads a
// reduction, and on any count a dynamic schedule with per-thread sums (the
// SPH wall particles', the penetration probe's rays), adds in an order that
// changes from run to run, and two uninterrupted runs already differ at
// round-off, which SPH amplifies: no run can then be compared bit for bit,
// and the test says so and leaves the proof to the one-thread test.
TEST(Restart, WithTheDefaultThreadsARestartIsBitIdenticalWhereverTheUninterruptedRunIsReproducible) {
  const std::string first = run_whole("", "restart/default_threads_1", kDefaultThreadsPorts.whole);
  const std::string second = run_whole("", "restart/default_threads_2", kDefaultThreadsPorts.whole);
  if (!same_table(first + "/coupler_history.csv", second + "/coupler_history.csv"))
    GTEST_SKIP() << "two uninterrupted runs with this machine's default threads differ at round-off (sums in an "
                    "order that changes from run to run); the one-thread test proves the restart";
  const std::string out = run_killed_and_restarted("", "restart/default_threads_killed", kDefaultThreadsPorts.restart);
  expect_same_files(first, out);
}

TEST(Restart, ARestartWithAnotherCaseOrWithoutACheckpointIsRefusedWithExit2) {
  const std::string out = fresh_out_dir("restart/refused");
  const std::string case_file = write_case(out, restart_case());
  const Result none = run(source_path("run_coupled.sh") + " " + case_file + " --restart " + out +
                          " --bind tcp://127.0.0.1:" + std::to_string(kRefusedPort));
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("no checkpoint"), std::string::npos) << none.output;

  // A checkpoint of the case as it was, and the case changed since.
  std::filesystem::create_directories(out + "/checkpoint");
  run_and_kill(case_file, out, 10, kRefusedPort);
  const std::string changed = write_case(fresh_out_dir("restart/changed"),
                                         std::regex_replace(restart_case(), std::regex("pump_pressure: 100e6"),
                                                            "pump_pressure: 120e6"));
  const Result other = run(source_path("run_coupled.sh") + " " + changed + " --restart " + out + " --bind tcp://127.0.0.1:" +
                           std::to_string(kRefusedPort));
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(read_text(out + "/coupler.log").find("another case"), std::string::npos) << read_text(out + "/coupler.log");
}

}  // namespace
}  // namespace awj::system_test
