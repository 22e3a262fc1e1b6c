// A solver killed mid-run with SIGKILL: the other processes exit non-zero
// within 5 s, with a message naming the lost participant, and every HDF5 file
// written so far opens.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "run_support.hpp"

namespace awj::system_test {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kStopWithinSeconds = 5.0;

bool alive(pid_t p) { return ::kill(p, 0) == 0; }

pid_t pid_of(const std::string& processes_file, const std::string& name) {
  std::ifstream in(processes_file);
  std::string n;
  pid_t p;
  while (in >> n >> p) if (n == name) return p;
  return -1;
}

TEST(LostParticipant, KilledSolverStopsTheOthersWithinSecondsAndLeavesReadableFiles) {
  const std::string out = fresh_out_dir("killed_sph");
  const std::string cmd = "AWJ_BIN_DIR='" + std::string(AWJ_BIN_DIR) + "' " + source_path("run_coupled.sh") + " " +
                          source_path("cases/jet_on_plate.textproto") + " --out " + out +
                          " --bind tcp://127.0.0.1:25104 > " + out + "/run_coupled.out 2>&1";
  const pid_t runner = fork();
  ASSERT_GE(runner, 0);
  if (runner == 0) {
    execl("/bin/bash", "bash", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the run is under way: a few snapshots of both solvers exist.
  const auto start = Clock::now();
  while (!(std::filesystem::exists(out + "/sph_000001.h5") && std::filesystem::exists(out + "/fem_000001.h5"))) {
    ASSERT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 300) << "the run never got going";
    int early = 0;
    ASSERT_EQ(waitpid(runner, &early, WNOHANG), 0) << "the run ended before it got going:\n"
                                                   << read_text(out + "/run_coupled.out");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const pid_t sph = pid_of(out + "/processes.txt", "sph_solver");
  const pid_t fem = pid_of(out + "/processes.txt", "fem_solver");
  const pid_t coupler = pid_of(out + "/processes.txt", "coupler");
  ASSERT_GT(sph, 0);
  ASSERT_GT(fem, 0);
  ASSERT_GT(coupler, 0);
  ASSERT_EQ(::kill(sph, SIGKILL), 0);
  const auto killed = Clock::now();

  int status = 0;
  while (waitpid(runner, &status, WNOHANG) == 0) {
    ASSERT_LT(std::chrono::duration<double>(Clock::now() - killed).count(), 30) << "run_coupled.sh hangs";
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double took = std::chrono::duration<double>(Clock::now() - killed).count();
  EXPECT_LT(took, kStopWithinSeconds);
  EXPECT_FALSE(alive(fem));
  EXPECT_FALSE(alive(coupler));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);

  const std::string said = read_text(out + "/run_coupled.out");
  EXPECT_NE(said.find("sph_solver was killed by signal 9"), std::string::npos) << said;
  EXPECT_NE(said.find("fem_solver failed (exit 1)"), std::string::npos) << said;
  EXPECT_NE(said.find("coupler failed (exit 1)"), std::string::npos) << said;
  const std::string coupler_log = read_text(out + "/coupler.log");
  EXPECT_NE(coupler_log.find("lost participant 'sph_solver' (particles)"), std::string::npos) << coupler_log;
  // A killed process and a cut link look alike to the socket: the message says both.
  EXPECT_NE(coupler_log.find("its connection was lost (its process ended or was killed, or the network to it failed"),
            std::string::npos)
      << coupler_log;
  const std::string fem_log = read_text(out + "/fem_solver.log");
  EXPECT_NE(fem_log.find("lost participant 'sph_solver'"), std::string::npos) << fem_log;
  EXPECT_NE(read_text(out + "/fem_solver_summary.json").find("\"ok\": false"), std::string::npos);

  const Hdf5Files files = check_hdf5_files(out);
  EXPECT_TRUE(files.unreadable.empty()) << files.unreadable.front() << " does not open";
  EXPECT_GE(files.count, 5);
}

}  // namespace
}  // namespace awj::system_test
