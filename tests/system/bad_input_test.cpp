// What a user sees when the input is wrong: one message naming file:line, the
// field, the value and what is allowed, and exit code 2, before anything runs.
// Also what a participant sees when its peer never comes.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>
#include <vector>

#include "run_support.hpp"

namespace awj::system_test {
namespace {

std::string write_case(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/case.textproto";
  std::ofstream(path) << text;
  return path;
}

const char* kSmallCoupled = R"(end_time: 1e-7
sph { jet { tip { x: 0 y: 0 z: 1e-4 } direction { x: 0 y: 0 z: -1 }
            diameter: 4e-4 length: 4e-4 speed: 100 spacing: 1e-4 } }
fem { material { density: -7860 }
      mesh { x { min: -1e-3 max: 1e-3 cells: 2 } y { min: -1e-3 max: 1e-3 cells: 2 } z { min: -1e-3 max: 0 cells: 1 } } }
)";

TEST(BadInput, RunCoupledRefusesNegativeDensityWithExitCode2BeforeStartingAnything) {
  const std::string out = fresh_out_dir("bad_density");
  const Result r = run_coupled(write_case(out, kSmallCoupled), out, 25110);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("case.textproto:4: fem.material.density = -7860: out of range: it must be > 0 (kg/m^3)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::ifstream(out + "/coupler.log").good()) << "nothing may start on a refused case";
}

// On a built tree run_coupled.sh checks that its programs are up to date
// without calling CMake, so a refused case is refused at once (0.2 s): the
// aim is under 2 s, and the test fails above 5 s, which leaves room for a
// loaded machine. Skipped where the suite's programs are not the tree's
// build/bin, or a source changed since they were built (then
// run_coupled.sh rebuilds them, as it should).
TEST(BadInput, ARefusedCaseIsRefusedAtOnceOnABuiltTree) {
  namespace fs = std::filesystem;
  constexpr double kSecondsLimit = 5.0;
  const fs::path bin = source_path("build/bin");
  std::error_code ec;
  if (!fs::equivalent(bin, AWJ_BIN_DIR, ec)) GTEST_SKIP() << "the suite's programs are not in " << bin;
  fs::file_time_type oldest = fs::file_time_type::max();
  for (const char* p : {"coupler", "sph_solver", "fem_solver"}) oldest = std::min(oldest, fs::last_write_time(bin / p));
  for (const char* dir : {"protocol", "sph_solver", "fem_solver", "coupler"})
    for (const auto& f : fs::recursive_directory_iterator(source_path(dir)))
      if (f.is_regular_file() && f.last_write_time() > oldest)
        GTEST_SKIP() << f.path() << " is newer than the programs: run_coupled.sh would rebuild them";
  const std::string out = fresh_out_dir("bad_density_fast");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run("env -u AWJ_BIN_DIR " + source_path("run_coupled.sh") + " " + write_case(out, kSmallCoupled) +
                       " --out " + out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("fem.material.density = -7860"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("setup: building"), std::string::npos) << r.output;
  EXPECT_LT(seconds, kSecondsLimit) << r.output;
}

TEST(BadInput, CouplerRefusesUnknownFieldWithExitCode2) {
  const std::string out = fresh_out_dir("bad_field");
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/coupler' --check --case " +
                       write_case(out, "end_time: 1\nend_tim: 2\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("case.textproto:2:8: unknown field 'end_tim' in awj.cases.Case"), std::string::npos)
      << r.output;
}

TEST(BadInput, CouplerRefusesPlasticAndJohnsonCookTogetherWithExitCode2) {
  const std::string out = fresh_out_dir("bad_plasticity");
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/coupler' --check --case " +
                       write_case(out, "end_time: 1e-6\nfem {\n  plastic { }\n  johnson_cook { }\n"
                                       "  mesh { x { min: 0 max: 1e-3 cells: 1 } y { min: 0 max: 1e-3 cells: 1 } "
                                       "z { min: 0 max: 1e-3 cells: 1 } }\n}\n"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("case.textproto:4: fem.johnson_cook: the case gives both 'plastic' (line 3) and "
                          "'johnson_cook'"),
            std::string::npos)
      << r.output;
}

TEST(BadInput, SolverRefusesWrongTypeWithExitCode2) {
  const std::string out = fresh_out_dir("bad_type");
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/fem_solver' --case " +
                       write_case(out, "end_time: \"soon\"\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("case.textproto:1:11: wrong type or syntax: Expected double"), std::string::npos)
      << r.output;
}

TEST(BadInput, ZeroEndTimeIsRefusedByTheSolverAlone) {
  const std::string out = fresh_out_dir("bad_end");
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/fem_solver' --case " +
                       write_case(out, "end_time: 0\nfem { mesh { } }\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("case.textproto:1: end_time = 0: out of range: it must be > 0 (s)"), std::string::npos)
      << r.output;
}

TEST(BadInput, MissingMeshIsRefusedWithWhatToAdd) {
  const std::string out = fresh_out_dir("bad_mesh");
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/fem_solver' --case " +
                       write_case(out, "end_time: 1\nfem { }\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("case.textproto:2: fem.mesh: missing. Add 'mesh {"), std::string::npos) << r.output;
}

TEST(BadInput, NegativeFailureStrainAndAFloatingNonReflectingRegionAreRefusedWithExitCode2) {
  const std::string out = fresh_out_dir("bad_erosion");
  const std::string mesh = "mesh { x { min: 0 max: 1e-3 cells: 2 } y { min: 0 max: 1e-3 cells: 2 } z { min: 0 max: 1e-3 cells: 2 } }";
  Result r = run(std::string("'") + AWJ_BIN_DIR + "/fem_solver' --case " +
                 write_case(out, "end_time: 1e-6\nfem { " + mesh + "\n plastic { failure_strain: -0.5 } }\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("case.textproto:3: fem.plastic.failure_strain = -0.5: out of range: it must be >= 0"),
            std::string::npos)
      << r.output;
  r = run(std::string("'") + AWJ_BIN_DIR + "/fem_solver' --case " +
          write_case(out, "end_time: 1e-6\nfem { " + mesh +
                              "\n non_reflecting { region { lo { x: 2e-3 y: 0 z: 0 } hi { x: 3e-3 y: 1e-3 z: 1e-3 } } } }\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("case.textproto:3: fem.non_reflecting[0].region = lo (0.002, 0, 0), hi (0.003, 0.001, 0.001): "
                          "holds no exterior face"),
            std::string::npos)
      << r.output;
}

TEST(BadInput, SolverAloneRefusesACoupledCase) {
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/sph_solver' --case " +
                       source_path("cases/jet_on_plate.textproto"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("this case couples an sph and an fem part; run it with ./run_coupled.sh"), std::string::npos)
      << r.output;
}

TEST(BadInput, SolverAloneRefusesACaseAskingForCheckpointsItWouldNotWrite) {
  const std::string out = fresh_out_dir("bad_input_alone_checkpoint");
  const std::string text = std::regex_replace(read_text(source_path("cases/bar_on_wall.textproto")),
                                              std::regex("^fem \\{", std::regex::multiline),
                                              "coupling { checkpoint { every_windows: 10 } }\nfem {");
  ASSERT_NE(text.find("checkpoint"), std::string::npos);
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/fem_solver' --case " + write_case(out, text) + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("coupling.checkpoint: a solver run alone (--case) writes no checkpoints"), std::string::npos)
      << r.output;
}

TEST(BadInput, UnknownOptionIsRefusedWithTheUsage) {
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/coupler' --cse x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown argument '--cse'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("usage: coupler --case FILE"), std::string::npos) << r.output;
}

// Every program explains itself: --help lists every option on stdout and
// exits 0 (the options each program's main declares); with no argument the
// coupler says what it misses instead of "cannot open the case file ''".
TEST(BadInput, EveryProgramsHelpListsItsOptionsAndExitsZero) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> programs{
      {"coupler", {"--case FILE", "--bind ENDPOINT", "--out DIR", "--check", "--quiet", "--help"}},
      {"sph_solver", {"--connect ENDPOINT", "--case FILE", "--out DIR", "--name NAME", "--join-timeout S", "--help"}},
      {"fem_solver", {"--connect ENDPOINT", "--case FILE", "--out DIR", "--name NAME", "--join-timeout S", "--help"}}};
  for (const auto& [program, options] : programs) {
    const Result r = run(std::string("'") + AWJ_BIN_DIR + "/" + program + "' --help");
    EXPECT_EQ(r.exit_code, 0) << program << "\n" << r.output;
    EXPECT_NE(r.output.find("usage: " + program), std::string::npos) << r.output;
    for (const std::string& o : options) EXPECT_NE(r.output.find(o), std::string::npos) << o << "\n" << r.output;
  }
  const Result bare = run(std::string("'") + AWJ_BIN_DIR + "/coupler'");
  EXPECT_EQ(bare.exit_code, 2) << bare.output;
  EXPECT_NE(bare.output.find("coupler: missing --case FILE"), std::string::npos) << bare.output;
}

// run_coupled.sh: --help prints its own documentation (every option, --only
// included, and no line of its code); an option without its value exits 2.
TEST(BadInput, RunCoupledHelpListsItsOptionsAndAMissingValueExitsTwo) {
  const std::string script = source_path("run_coupled.sh");
  const Result help = run(script + " --help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  for (const char* o : {"--out DIR", "--bind ENDPOINT", "--only", "Exit code"})
    EXPECT_NE(help.output.find(o), std::string::npos) << o << "\n" << help.output;
  EXPECT_EQ(help.output.find("set -uo"), std::string::npos) << help.output;
  for (const char* o : {"--out", "--bind", "--only"}) {
    const Result r = run(script + " " + o);
    EXPECT_EQ(r.exit_code, 2) << o << "\n" << r.output;
    EXPECT_NE(r.output.find(std::string(o) + " needs"), std::string::npos) << r.output;
  }
}

// One run per output folder: a second run_coupled.sh into a folder a run is
// writing exits 2 naming the folder and the run holding it, and touches none
// of the first run's files (it once truncated the logs and replaced
// processes.txt before its coupler failed to bind).
TEST(BadInput, ASecondRunIntoABusyFolderIsRefusedAndLeavesTheFirstRunsFilesUntouched) {
  const std::string out = fresh_out_dir("busy_folder");
  const std::string script = source_path("run_coupled.sh");
  const Result first = run(script + " jet_on_plate --out " + out + " --bind tcp://127.0.0.1:25301 > " + out +
                           "/first.txt 2>&1 & echo $!");
  const std::string pid = first.output.substr(0, first.output.find('\n'));
  ASSERT_FALSE(pid.empty()) << first.output;
  const auto started = std::chrono::steady_clock::now();
  while (!std::filesystem::exists(out + "/processes.txt") &&
         std::chrono::steady_clock::now() - started < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(std::filesystem::exists(out + "/processes.txt")) << read_text(out + "/first.txt");
  const std::string processes = read_text(out + "/processes.txt");
  const auto log_size = std::filesystem::file_size(out + "/coupler.log");

  const Result second = run(script + " jet_on_plate --out " + out + " --bind tcp://127.0.0.1:25302");
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find(out + " is in use by another run (run_coupled.sh pid " + pid), std::string::npos)
      << second.output;
  EXPECT_EQ(read_text(out + "/processes.txt"), processes);
  EXPECT_GE(std::filesystem::file_size(out + "/coupler.log"), log_size);

  run("kill -TERM " + pid);
  // The first run stops all its programs; then the folder is free again.
  const Result freed = run("true; for i in $(seq 1 150); do flock -n " + out + "/.run_coupled.lock true && exit 0; sleep 0.1; done; exit 1");
  EXPECT_EQ(freed.exit_code, 0) << read_text(out + "/first.txt");
}

TEST(BadInput, SolverGivenAMalformedEndpointExitsWithCode2NamingIt) {
  // "tcp://" fails the syntax check; "tcp://*:PORT" passes it (a coupler may
  // bind every interface) but ZeroMQ refuses to connect to it.
  Result r = run(std::string("'") + AWJ_BIN_DIR + "/fem_solver' --connect tcp:// --out " + fresh_out_dir("bad_connect"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("fem_solver: error: the coupler's endpoint 'tcp://': has no HOST:PORT after tcp://"),
            std::string::npos)
      << r.output;
  r = run(std::string("'") + AWJ_BIN_DIR + "/sph_solver' --connect 'tcp://*:25113' --out " + fresh_out_dir("bad_connect"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sph_solver: error: cannot connect to the coupler at 'tcp://*:25113'"), std::string::npos)
      << r.output;
}

TEST(BadInput, CouplerBindingAPortAbove65535StopsInsteadOfTakingItModulo65536) {
  const std::string out = fresh_out_dir("bad_bind");
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/coupler' --case " + source_path("cases/bar_on_wall.textproto") +
                       " --bind tcp://127.0.0.1:99999 --quiet --out " + out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot bind the coupler to 'tcp://127.0.0.1:99999': port 99999 is outside 1..65535"),
            std::string::npos)
      << r.output;
}

TEST(BadInput, SolverJoinTimeoutBeyondADayIsRefusedInsteadOfOverflowing) {
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/sph_solver' --connect tcp://127.0.0.1:25114 --join-timeout 1e300");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sph_solver: --join-timeout needs seconds in [1, 86400], got '1e300'"), std::string::npos)
      << r.output;
}

TEST(MissingPeer, ParticipantGivesUpOnAnAbsentCouplerNamingTheEndpoint) {
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/sph_solver' --connect tcp://127.0.0.1:25111 --join-timeout 1 --out " +
                       fresh_out_dir("no_coupler"));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("tcp://127.0.0.1:25111"), std::string::npos) << r.output;
  EXPECT_LT(s, 10.0);
}

TEST(MissingPeer, CouplerGivesUpOnAParticipantThatNeverJoinsNamingIt) {
  const std::string out = fresh_out_dir("no_participant");
  std::string text = kSmallCoupled;
  text.replace(text.find("density: -7860"), 14, "density: 7860");
  text += "coupling { join_timeout: 1 }\n";
  const Result r = run(std::string("'") + AWJ_BIN_DIR + "/coupler' --case " + write_case(out, text) +
                       " --bind tcp://127.0.0.1:25112 --out " + out + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no particles, surface participant joined within 1"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace awj::system_test
