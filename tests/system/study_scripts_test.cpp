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

}  // namespace
}  // namespace awj::system_test
