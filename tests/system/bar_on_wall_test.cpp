// cases/bar_on_wall, fem_solver alone: an elastic bar in 1-D strain strikes a
// rigid wall and rebounds elastically, so the wall's impulse is 2 m v and the
// bar leaves with its momentum reversed (elastic bar impact, e.g. Graff, Wave
// Motion in Elastic Solids, 1975, sect. 2.1). The contact stress rho c_p v and
// the contact time 2L/c_p are checked on the same bar in tests/fem
// (ElasticBarOnRigidWallGivesStressRhoCVAndDuration2LOverC). Tolerance 3 %.
#include <gtest/gtest.h>

#include <cmath>

#include "protocol/case_file.hpp"
#include "run_support.hpp"

namespace awj::system_test {
namespace {

constexpr double kTolerance = 0.03;

TEST(BarOnWall, BarRunAloneReboundsWithImpulseTwoMV) {
  const std::string case_file = source_path("cases/bar_on_wall.textproto");
  const cases::Case c = protocol::load_case(case_file);
  const auto& m = c.fem().mesh();
  const double volume = (m.x().max() - m.x().min()) * (m.y().max() - m.y().min()) * (m.z().max() - m.z().min());
  const double mass = c.fem().material().density() * volume;
  const double v = std::abs(c.fem().initial_velocity().z());
  const double l = m.z().max() - m.z().min();
  const double lambda_2mu = c.fem().material().young() * (1 - c.fem().material().poisson()) /
                            ((1 + c.fem().material().poisson()) * (1 - 2 * c.fem().material().poisson()));
  const double cp = std::sqrt(lambda_2mu / c.fem().material().density());
  ASSERT_GT(c.end_time(), 2 * l / cp);  // the contact is over by the end

  const std::string out = fresh_out_dir("bar_on_wall");
  const Result r = run("cd " + out + " && '" + std::string(AWJ_BIN_DIR) + "/fem_solver' --case " + case_file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double impulse = json_numbers(out + "/fem_solver_summary.json", "wall_impulse_normal").at(0);
  const double pz = json_numbers(out + "/fem_solver_summary.json", "momentum_final").at(2);
  std::printf("wall impulse %.5g N s (2 m v = %.5g), final momentum %.5g (m v = %.5g)\n", impulse, 2 * mass * v, pz,
              mass * v);
  EXPECT_NEAR(impulse, 2 * mass * v, kTolerance * 2 * mass * v);
  EXPECT_NEAR(pz, mass * v, kTolerance * mass * v);
}

}  // namespace
}  // namespace awj::system_test
