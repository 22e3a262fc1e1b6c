// User-selectable numerics (Numerics: kernel, delta, xsph): defaults,
// validation, density diffusion, XSPH and conservation with everything on.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sph_solver/fluid_dynamics.hpp"
#include "sph_solver/neighbour_grid.hpp"
#include "sph_solver/solver.hpp"
#include "test_scenes.hpp"

namespace awj::sph {
namespace {

using test::colliding_columns;
using test::momentum_scale;

Config block_at_rest() {
  Config config;
  config.jets.push_back(JetColumn{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), 1.6e-3, 1.6e-3, 0.0, 1e-4});
  return config;
}

// Deterministic velocities of a few m/s (splitmix64, so no library RNG).
void randomise_velocities(Particles& q) {
  std::uint64_t state = 12345;
  auto next = [&state]() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53 * 2.0 - 1.0;  // [-1, 1)
  };
  for (std::size_t i = 0; i < q.size(); ++i) {
    q.vx[i] = 5.0 * next();
    q.vy[i] = 5.0 * next();
    q.vz[i] = 5.0 * next();
  }
}

void expect_bitwise_equal(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.y[i], b.y[i]) << i;
    ASSERT_EQ(a.z[i], b.z[i]) << i;
    ASSERT_EQ(a.vx[i], b.vx[i]) << i;
    ASSERT_EQ(a.vy[i], b.vy[i]) << i;
    ASSERT_EQ(a.vz[i], b.vz[i]) << i;
    ASSERT_EQ(a.rho[i], b.rho[i]) << i;
    ASSERT_EQ(a.e[i], b.e[i]) << i;
  }
}

// The defaults keep the earlier numerics: a run with default Numerics and one
// with the defaults spelt out agree bitwise (tolerance 0), and switching any
// option on does change the run (so the comparison is not vacuous).
TEST(Numerics, DefaultsAreBitIdenticalToExplicitDefaults) {
  const Numerics defaults;
  EXPECT_EQ(defaults.kernel, Numerics::Kernel::CubicSpline);
  EXPECT_EQ(defaults.delta, 0.0);
  EXPECT_EQ(defaults.xsph, 0.0);
  Config explicit_config = colliding_columns();
  explicit_config.numerics.kernel = Numerics::Kernel::CubicSpline;
  explicit_config.numerics.delta = 0.0;
  explicit_config.numerics.xsph = 0.0;
  Solver a(colliding_columns()), b(explicit_config);
  for (int n = 0; n < 40; ++n) {
    const double dt = a.stable_dt();
    ASSERT_EQ(dt, b.stable_dt());
    a.step(dt);
    b.step(dt);
  }
  expect_bitwise_equal(a.particles(), b.particles());

  Config wendland = colliding_columns();
  wendland.numerics.kernel = Numerics::Kernel::WendlandC2;
  Solver c(wendland);
  for (int n = 0; n < 40; ++n) c.step(a.stable_dt());
  bool differs = false;
  for (std::size_t i = 0; i < c.particles().size(); ++i) differs = differs || c.particles().rho[i] != a.particles().rho[i];
  EXPECT_TRUE(differs);
}

void expect_refused(const Config& config, const std::string& field, const std::string& value) {
  try {
    validate_config(config);
    ADD_FAILURE() << field << " = " << value << " was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(field + " = " + value), std::string::npos) << message;
  }
  EXPECT_THROW(Solver{config}, std::invalid_argument);
}

// delta and xsph must lie in [0, 1] (brief: Molteni & Colagrossi use 0.1,
// Monaghan 1989 0.5); the kernel must be one of the enumerators.
TEST(Numerics, BadNumericsValuesAreRefusedNamingTheField) {
  for (const auto& [value, text] : {std::pair{-0.1, std::string("-0.10000000000000001")}, std::pair{1.5, std::string("1.5")},
                                    std::pair{std::nan(""), std::string("nan")}}) {
    Config config = block_at_rest();
    config.numerics.delta = value;
    expect_refused(config, "numerics.delta", text);
    config = block_at_rest();
    config.numerics.xsph = value;
    expect_refused(config, "numerics.xsph", text);
  }
  Config config = block_at_rest();
  config.numerics.kernel = static_cast<Numerics::Kernel>(7);
  expect_refused(config, "numerics.kernel", "7");
  // The end points are allowed.
  config = block_at_rest();
  config.numerics.delta = 1.0;
  config.numerics.xsph = 1.0;
  EXPECT_NO_THROW(validate_config(config));
}

// delta-SPH (Molteni & Colagrossi 2009, CPC 180:861, eq. 5) is proportional to
// rho_j - rho_i, so at uniform density it is exactly zero (tolerance 0). With
// v = 0 the continuity term vanishes too, so drho/dt is the diffusion alone:
// a single raised density must decrease and its neighbours increase, and as
// the pair term V_i V_j (...) is antisymmetric, sum_i V_i drho_i/dt = 0 up to
// round-off: 1e-12 of sum_i V_i |drho_i/dt|.
TEST(Numerics, DensityDiffusionVanishesForUniformDensityAndSmoothsAPeak) {
  for (const auto kernel : {Numerics::Kernel::CubicSpline, Numerics::Kernel::WendlandC2}) {
    Config config = block_at_rest();
    config.numerics.kernel = kernel;
    config.numerics.delta = 0.1;
    Solver solver(config);
    Particles& q = solver.particles_mutable();
    for (std::size_t i = 0; i < q.size(); ++i) q.rho[i] = 1001.0;
    solver.recompute_rates();
    for (std::size_t i = 0; i < q.size(); ++i) ASSERT_EQ(q.drho_dt[i], 0.0) << i;

    // Peak at the particle nearest the block centre (axis, depth 0.8 mm).
    std::size_t peak = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double d = std::hypot(q.x[i], q.y[i], q.z[i] - 0.8e-3);
      if (d < best) best = d, peak = i;
    }
    for (std::size_t i = 0; i < q.size(); ++i) q.rho[i] = 1000.0;
    q.rho[peak] = 1010.0;
    solver.recompute_rates();
    EXPECT_LT(q.drho_dt[peak], 0.0);
    int raised = 0;
    double net = 0.0, magnitude = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double volume = q.mass[i] / q.rho[i];
      net += volume * q.drho_dt[i];
      magnitude += volume * std::abs(q.drho_dt[i]);
      if (i == peak) continue;
      EXPECT_GE(q.drho_dt[i], 0.0) << i;
      if (q.drho_dt[i] > 0.0) ++raised;
    }
    EXPECT_GT(raised, 20);  // every neighbour within 2h (about 70 on this lattice)
    EXPECT_GT(magnitude, 0.0);
    EXPECT_LT(std::abs(net), 1e-12 * magnitude);

    // With delta = 0 the same state has no density rate at all.
    Config off = block_at_rest();
    off.numerics.kernel = kernel;
    Solver plain(off);
    Particles& r = plain.particles_mutable();
    r.rho = q.rho;
    plain.recompute_rates();
    for (std::size_t i = 0; i < r.size(); ++i) ASSERT_EQ(r.drho_dt[i], 0.0) << i;
  }
}

// XSPH (Monaghan 1989, JCP 82:1) changes only where particles move, never v,
// so sum m v is untouched. (1) The correction m_i dv_i is a sum of pairwise
// antisymmetric terms m_i m_j W_ij (v_j - v_i)/rho_ij, so sum_i m_i dv_i = 0 up
// to round-off (1e-12 of sum_i m_i |dv_i|): the centre of mass still moves
// with P/M. (2) Over 20 steps of a block with random velocities, momentum is
// kept to round-off (1e-12 of sum m|v|, as in conservation_test.cpp) while the
// positions do differ from a run without XSPH.
TEST(Numerics, XsphLeavesMomentumUnchanged) {
  Config config = block_at_rest();
  config.numerics.xsph = 0.5;
  Solver solver(config);
  Particles& q = solver.particles_mutable();
  randomise_velocities(q);
  solver.recompute_rates();

  NeighbourGrid grid;
  grid.build(q, 2.0 * q.h[0]);
  FluidDynamics dynamics(config.numerics);
  dynamics.compute_xsph_correction(q, grid);
  Eigen::Vector3d net = Eigen::Vector3d::Zero();
  double magnitude = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Eigen::Vector3d dv(dynamics.xsph_dvx()[i], dynamics.xsph_dvy()[i], dynamics.xsph_dvz()[i]);
    net += q.mass[i] * dv;
    magnitude += q.mass[i] * dv.norm();
  }
  EXPECT_GT(magnitude, 0.0);
  EXPECT_LT(net.norm(), 1e-12 * magnitude);

  Config plain_config = block_at_rest();
  Solver plain(plain_config);
  plain.particles_mutable().vx = q.vx;
  plain.particles_mutable().vy = q.vy;
  plain.particles_mutable().vz = q.vz;
  plain.recompute_rates();
  const Eigen::Vector3d p0 = solver.momentum();
  ASSERT_EQ(p0, plain.momentum());
  const double scale = momentum_scale(q);
  for (int n = 0; n < 20; ++n) {
    const double dt = solver.stable_dt();
    solver.step(dt);
    plain.step(dt);
  }
  EXPECT_LT((solver.momentum() - p0).norm() / scale, 1e-12);
  double shift = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) shift = std::max(shift, std::abs(solver.particles().x[i] - plain.particles().x[i]));
  EXPECT_GT(shift, 0.0);
}

// The collision of conservation_test.cpp with every option on (Wendland C2,
// delta = 0.1, xsph = 0.5): all pair terms of the momentum equation are still
// antisymmetric, so sum m v is kept to round-off, 1e-12 of sum m|v|.
TEST(Numerics, IsolatedFluidWithAllOptionsConservesMomentumToRoundOff) {
  Config config = colliding_columns();
  config.numerics.kernel = Numerics::Kernel::WendlandC2;
  config.numerics.delta = 0.1;
  config.numerics.xsph = 0.5;
  Solver solver(config);
  const Eigen::Vector3d p0 = solver.momentum();
  const double scale = momentum_scale(solver.particles());
  double peak_pressure = 0.0;
  for (int n = 0; n < 200; ++n) {
    solver.step(solver.stable_dt());
    peak_pressure = std::max(peak_pressure, solver.max_pressure());
  }
  // The columns really collided (water-hammer scale rho0 c0 v, as there).
  EXPECT_GT(peak_pressure, 0.1 * 1000.0 * 1480.0 * 100.0);
  EXPECT_LT((solver.momentum() - p0).norm() / scale, 1e-12);
}

}  // namespace
}  // namespace awj::sph
