// Hydrostatic balance of a uniform block.

#include <gtest/gtest.h>

#include <cmath>

#include "sph_solver/solver.hpp"

namespace awj::sph {
namespace {

Config block_at_rest() {
  Config config;
  config.jets.push_back(JetColumn{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), 1.6e-3, 1.6e-3, 0.0, 1e-4});
  return config;
}

// At p = 0 and v = 0 every SPH rate vanishes identically, so the block stays
// exactly at rest over many steps (no spurious forces from the grid or
// integrator): velocities must remain exactly zero.
TEST(StaticFluid, StaticFluidAtRestStaysAtRest) {
  Solver solver(block_at_rest());
  for (int n = 0; n < 50; ++n) solver.step(solver.stable_dt());
  const Particles& q = solver.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    ASSERT_EQ(q.vx[i], 0.0);
    ASSERT_EQ(q.vy[i], 0.0);
    ASSERT_EQ(q.vz[i], 0.0);
    ASSERT_EQ(q.rho[i], 1000.0);
  }
}

// Stronger check: uniform compression (p > 0). On a regular lattice the
// pressure gradient sum_j m_j 2 p/rho^2 grad W_ij cancels by the lattice's
// point symmetry for every particle whose whole support (2h) lies inside the
// block (Monaghan 1992, ARAA 30:543, sect. 3: a constant field has zero SPH
// gradient on a symmetric particle set). The residual is rounding of the
// positions (~1e-16 |x| / spacing ~ 1e-14 relative); 1e-10 of the one-sided
// magnitude p/(rho h) is the tolerance. Near the free surface the block must
// accelerate outward, which shows the check is not vacuous.
TEST(StaticFluid, UniformlyCompressedBlockIsInBalanceInItsInterior) {
  Solver solver(block_at_rest());
  Particles& q = solver.particles_mutable();
  for (std::size_t i = 0; i < q.size(); ++i) q.rho[i] = 1001.0;
  solver.recompute_rates();
  const double p = q.p[0];
  ASSERT_GT(p, 1e6);
  const double h = q.h[0];
  const double scale = p / (q.rho[0] * h);
  const double radius = 0.8e-3, length = 1.6e-3;
  int interior = 0, surface_outward = 0, surface = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double r = std::hypot(q.x[i], q.y[i]);
    const double depth = q.z[i];  // flow along -z, so the column lies at z > 0
    const bool inside = r < radius - 2.0 * h && depth > 2.0 * h && depth < length - 2.0 * h;
    const double a = std::sqrt(q.ax[i] * q.ax[i] + q.ay[i] * q.ay[i] + q.az[i] * q.az[i]);
    if (inside) {
      ++interior;
      EXPECT_LT(a, 1e-10 * scale) << "particle " << i;
      EXPECT_EQ(q.drho_dt[i], 0.0);
    } else if (r > radius - 0.5 * h && depth > 2.0 * h && depth < length - 2.0 * h) {
      ++surface;
      // Outward radial acceleration on the mantle.
      if (q.ax[i] * q.x[i] + q.ay[i] * q.y[i] > 0.01 * scale * r) ++surface_outward;
    }
  }
  EXPECT_GT(interior, 100);
  EXPECT_GT(surface, 0);
  EXPECT_EQ(surface_outward, surface);
}

}  // namespace
}  // namespace awj::sph
