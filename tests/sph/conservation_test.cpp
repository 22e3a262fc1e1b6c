// Conservation properties of the solver.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph_solver/solver.hpp"
#include "test_scenes.hpp"

namespace awj::sph {
namespace {

using test::colliding_columns;
using test::momentum_scale;

// Pairwise forces are antisymmetric (Monaghan 1992, ARAA 30:543, sect. 3) and
// a constant-dt-per-step Verlet kick conserves sum m v exactly in exact
// arithmetic; in doubles only round-off remains: 1e-12 of sum m|v|.
TEST(SolverConservation, IsolatedSphFluidConservesMomentumToRoundOff) {
  Solver solver(colliding_columns());
  const Eigen::Vector3d p0 = solver.momentum();
  const double scale = momentum_scale(solver.particles());
  ASSERT_GT(solver.particles().size(), 1500u);
  ASSERT_LT(solver.particles().size(), 2500u);
  double peak_pressure = 0.0;
  for (int n = 0; n < 200; ++n) {
    solver.step(solver.stable_dt());
    peak_pressure = std::max(peak_pressure, solver.max_pressure());
  }
  // The columns really collided: the peak pressure is a sizeable fraction of
  // the water-hammer pressure rho0 c0 v (v ~ 100 m/s each side here).
  EXPECT_GT(peak_pressure, 0.1 * 1000.0 * 1480.0 * 100.0);
  EXPECT_LT((solver.momentum() - p0).norm() / scale, 1e-12);
}

// With f_ext held constant, every half kick adds f dt/2, so the momentum gained
// over [t0, t_end] is F (t_end - t0); internal forces cancel to round-off:
// 1e-12 relative to F T. The last sub-step is shortened to land on t_end.
TEST(SolverConservation, ExternalForceHeldOverAWindowAddsExactlyForceTimesDuration) {
  Config config;
  config.jets.push_back(JetColumn{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), 1e-3, 1e-3, 0.0, 1e-4});
  Solver solver(config);
  Particles& q = solver.particles_mutable();
  Eigen::Vector3d total_force = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < q.size(); i += 7) {
    q.fx_ext[i] = 1e-3;
    q.fy_ext[i] = -2e-3;
    q.fz_ext[i] = 5e-4;
    total_force += Eigen::Vector3d(q.fx_ext[i], q.fy_ext[i], q.fz_ext[i]);
  }
  const Eigen::Vector3d p0 = solver.momentum();
  const double t_end = 1.0e-6;
  const double dt = solver.stable_dt();
  ASSERT_GT(t_end / dt, 5.0);  // several sub-steps
  ASSERT_NE(std::fmod(t_end, dt), 0.0);
  const int taken = solver.advance_to(t_end);
  EXPECT_EQ(solver.time(), t_end);
  EXPECT_EQ(solver.steps(), taken);
  EXPECT_GE(taken, 6);
  const Eigen::Vector3d gained = solver.momentum() - p0;
  const Eigen::Vector3d expected = total_force * t_end;
  EXPECT_LT((gained - expected).norm(), 1e-12 * expected.norm());
  // Advancing to the current time is a no-op.
  EXPECT_EQ(solver.advance_to(t_end), 0);
  EXPECT_THROW(solver.advance_to(0.5 * t_end), std::invalid_argument);
}

TEST(SolverConservation, SolverWithoutParticlesAdvancesTime) {
  Solver solver(Config{});
  EXPECT_TRUE(std::isinf(solver.stable_dt()));
  solver.advance_to(1e-3);
  EXPECT_EQ(solver.time(), 1e-3);
  EXPECT_EQ(solver.max_pressure(), 0.0);
}

}  // namespace
}  // namespace awj::sph
