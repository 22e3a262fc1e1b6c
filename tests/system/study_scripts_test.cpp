// The study commands that are not run by the suite (they take minutes) still
// have to work on the cases as they are: each one's case edits are checked
// here without running the cases.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "run_support.hpp"

namespace awj::system_test {
namespace {

// scripts/run_time_vs_error.py --check writes every setting's case (11 per
// case, two cases) and has the coupler's checker accept it; a setting that
// no longer finds its line, changes nothing, or makes a refused case fails.
TEST(RunTimeVsError, EverySettingMakesACaseTheCheckerAcceptsAndThatDiffersFromTheCase) {
  constexpr int kSettings = 2 * 12;
  const std::string out = fresh_out_dir("run_time_vs_error_check");
  const Result r = run("/usr/bin/python3 " + source_path("scripts/run_time_vs_error.py") + " --check --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  int accepted = 0;
  for (std::string line; std::getline(lines, line);) accepted += line.ends_with(": accepted");
  EXPECT_EQ(accepted, kSettings) << r.output;
}

// scripts/mesh_convergence.py --check on the default case from mesh level
// `first` on, `levels` meshes.
Result check_default_case_meshes(const std::string& name, int first, int levels) {
  return run("/usr/bin/python3 " + source_path("scripts/mesh_convergence.py") + " --case " +
             source_path("cases/awjm_100MPa.textproto") + " --first-level " + std::to_string(first) + " --levels " +
             std::to_string(levels) + " --check --out " + fresh_out_dir(name));
}

// scripts/mesh_convergence.py --first-level -1 --levels 3 --check writes the
// default case one mesh coarser, as it is and one finer (docs/awjm.md, "The
// default on three meshes"): every cell count N becomes round(N 1.5^k), so the
// case's 24 x 24 x 20 cells give 16 x 16 x 13 and 36 x 36 x 30, and the
// checker accepts all three.
TEST(MeshConvergence, TheDefaultCaseOneMeshCoarserAsItIsAndOneFinerAreAcceptedByTheChecker) {
  const Result r = check_default_case_meshes("mesh_convergence_check", -1, 3);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* line : {"awjm_100MPa_m-1: cells 16 x 16 x 13: accepted", "awjm_100MPa_m0: cells 24 x 24 x 20: accepted",
                           "awjm_100MPa_m1: cells 36 x 36 x 30: accepted"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
}

// Coarsened until two levels give the same mesh, the study would compare a
// mesh with itself: refused with exit code 2, naming the levels.
TEST(MeshConvergence, LevelsThatGiveTheSameMeshAreRefusedWithExit2) {
  const Result r = check_default_case_meshes("mesh_convergence_same", -9, 2);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("levels -9 and -8 give the same cells, 1 x 1 x 1"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace awj::system_test
