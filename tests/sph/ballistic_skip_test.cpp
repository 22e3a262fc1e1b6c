// The ballistic skip (sph_solver/ballistic_skip.cpp): a particle whose
// support moves with it skips the pair loops. References: for a support in
// uniform motion at rest density and zero pressure every pair term of the
// rate equations is exactly zero (fluid_dynamics.hpp: the pressure term with
// p, viscosity and continuity with v_ij, density diffusion with rho_i -
// rho_j), so the skip must not change the answer beyond round-off (1e-12 of
// the column's length and speed, the acceptance of issue "Fast"); and a
// particle that another column's particle has come within reach of must
// take the pair loop in that very evaluation.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph_solver/solver.hpp"
#include "test_scenes.hpp"

namespace awj::sph {
namespace {

constexpr double kRoundOff = 1e-12;

// The coarse AWJM cases' low-dissipation numerics (cases/awjm_coarse_100MPa).
Numerics low_dissipation(bool skip) {
  Numerics n;
  n.h_over_spacing = 1.6;
  n.alpha = 0.05;
  n.beta = 0.0;
  n.delta = 0.1;
  n.shifting = 2.0;
  n.ballistic_skip = skip;
  return n;
}

// A 1 mm column, 3 mm long, at 300 m/s down z under gravity.
Config free_column(bool skip) {
  Config c;
  c.numerics = low_dissipation(skip);
  c.jets.push_back(JetColumn{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), 1e-3, 3e-3, 300.0, 1.275e-4});
  c.gravity = Eigen::Vector3d(0, 0, -9.81);
  return c;
}

TEST(BallisticSkip, AFreeFlyingColumnSkippedEndsAsTheFullComputationEnds) {
  Solver full(free_column(false)), skipped(free_column(true));
  for (int s = 0; s < 200; ++s) {
    const double dt = full.stable_dt();
    EXPECT_EQ(skipped.stable_dt(), dt);
    full.step(dt);
    skipped.step(dt);
  }
  ASSERT_EQ(full.time(), skipped.time());
  const Particles &a = full.particles(), &b = skipped.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a.x[i], b.x[i], kRoundOff * 3e-3) << i;
    EXPECT_NEAR(a.z[i], b.z[i], kRoundOff * 3e-3) << i;
    EXPECT_NEAR(a.vz[i], b.vz[i], kRoundOff * 300.0) << i;
    EXPECT_EQ(a.rho[i], b.rho[i]) << i;
  }
  // Every particle of the column flew ballistically at every evaluation.
  EXPECT_EQ(skipped.ballistic_evaluations(), skipped.rate_evaluations());
  EXPECT_EQ(full.ballistic_evaluations(), 0);
}

TEST(BallisticSkip, AParticleThatTheOtherColumnReachesTakesThePairLoopInThatEvaluation) {
  Config c = test::colliding_columns();
  c.numerics.ballistic_skip = true;
  Solver solver(c);
  const std::size_t count = solver.particles().size();
  // Which column each particle is of, by its initial direction.
  std::vector<int> column(count);
  for (std::size_t i = 0; i < count; ++i) column[i] = solver.particles().vy[i] > 0 ? 1 : 0;
  const double reach = 2.0 * solver.particles().h[0];  // support 2h (kernel.hpp), h uniform
  std::size_t first = 0, last = 0;
  for (int s = 0; s < 40; ++s) {
    solver.step(solver.stable_dt());
    const Particles& q = solver.particles();
    const auto& ballistic = solver.ballistic();
    ASSERT_EQ(ballistic.size(), count);
    std::size_t quiet = 0;
    for (std::size_t i = 0; i < count; ++i) {
      quiet += ballistic[i];
      if (!ballistic[i]) continue;
      for (std::size_t j = 0; j < count; ++j) {
        if (column[j] == column[i]) continue;
        const double dx = q.x[i] - q.x[j], dy = q.y[i] - q.y[j], dz = q.z[i] - q.z[j];
        ASSERT_GE(dx * dx + dy * dy + dz * dz, reach * reach)
            << "step " << s + 1 << ": particle " << i << " skipped with particle " << j << " of the other column within reach";
      }
    }
    if (s == 0) first = quiet;
    last = quiet;
  }
  // The columns' far ends fly on; the collision spreads back into them.
  EXPECT_GT(first, count / 2);
  EXPECT_LT(last, first);
}

TEST(BallisticSkip, TheToleranceBoundsTheVelocityNoiseThatIsSkipped) {
  // A column at rest whose particles carry a velocity noise of 1e-3 m/s.
  auto quiet_share = [](double tolerance) {
    Config c = free_column(true);
    c.gravity = Eigen::Vector3d::Zero();
    c.jets[0].speed = 0.0;
    c.numerics.ballistic_tolerance = tolerance;
    Solver solver(c);
    Particles& q = solver.particles_mutable();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> noise(-0.5e-3, 0.5e-3);
    for (std::size_t i = 0; i < q.size(); ++i) q.vx[i] = noise(rng);
    solver.recompute_rates();
    std::size_t quiet = 0;
    for (unsigned char b : solver.ballistic()) quiet += b;
    return static_cast<double>(quiet) / static_cast<double>(q.size());
  };
  EXPECT_EQ(quiet_share(2e-3), 1.0);   // every difference (< 1e-3) within it
  EXPECT_EQ(quiet_share(1e-5), 0.0);   // no support is that uniform
}

TEST(BallisticSkip, AUniformColumnUnderPressureIsNotSkipped) {
  // 1 % over the rest density: p ~ 22 MPa, whose kernel deficit at the free
  // surface pushes the surface out (the full computation's rates are not
  // zero there), far beyond rho c tol / 2 for any allowed tolerance.
  Config c = free_column(true);
  c.numerics.ballistic_tolerance = 1.0;
  Solver solver(c);
  Particles& q = solver.particles_mutable();
  for (std::size_t i = 0; i < q.size(); ++i) q.rho[i] *= 1.01;
  solver.recompute_rates();
  std::size_t quiet = 0;
  for (unsigned char b : solver.ballistic()) quiet += b;
  EXPECT_EQ(quiet, 0u);
}

}  // namespace
}  // namespace awj::sph
