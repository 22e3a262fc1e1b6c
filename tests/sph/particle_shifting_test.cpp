// Fickian particle shifting (particle_shifting.cpp; Lind et al. 2012,
// Skillen et al. 2013): delta r_i = -A h |v_i| dt grad C_i. The reference is
// the formula itself, with C and grad C summed here over every particle and
// dummy by brute force; tolerance 1e-12 of the shift (round-off of the sums).
// By symmetry an ordered lattice has grad C = 0 in its interior.
#include <gtest/gtest.h>

#include <cmath>

#include "sph_solver/fluid_dynamics.hpp"
#include "sph_solver/kernel.hpp"
#include "sph_solver/solver.hpp"

namespace awj::sph {
namespace {

constexpr double kRoundOff = 1e-12;
constexpr double kSpacing = 1e-4;
constexpr double kCoefficient = 2.0;  // Skillen et al. 2013's A
constexpr double kDt = 1e-8;
constexpr double kSpeed = 10.0;

// A 1.2 x 1.2 x 1.2 mm block of water on z = 0 moving at kSpeed along x.
Particles moving_block() {
  Config config;
  config.blocks.push_back(FluidBlock{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.2e-3, 1.2e-3, 1.2e-3), kSpacing});
  Solver solver(config);
  Particles q = solver.particles();
  for (double& v : q.vx) v = kSpeed;
  return q;
}

// The particle nearest to (x, y, z).
std::size_t nearest(const Particles& q, double x, double y, double z) {
  std::size_t best = 0;
  double d_best = 1e300;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double d = std::hypot(q.x[i] - x, q.y[i] - y, q.z[i] - z);
    if (d < d_best) d_best = d, best = i;
  }
  return best;
}

struct Concentration {
  double c = 0;
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
};

// C_i and grad C_i over every water particle (not `skip`) and dummy, brute force.
Concentration concentration(const Particles& q, std::size_t i, const WallParticles* walls = nullptr,
                            std::size_t skip = static_cast<std::size_t>(-1)) {
  Concentration out;
  const Eigen::Vector3d xi(q.x[i], q.y[i], q.z[i]);
  auto add = [&](const Eigen::Vector3d& xj, double volume, double h) {
    const Eigen::Vector3d r = xi - xj;
    out.c += volume * CubicSplineKernel::value(r.norm(), h);
    out.gradient += volume * CubicSplineKernel::gradient_factor(r.norm(), h) * r;
  };
  for (std::size_t j = 0; j < q.size(); ++j)
    if (j != skip) add({q.x[j], q.y[j], q.z[j]}, q.mass[j] / q.rho[j], 0.5 * (q.h[i] + q.h[j]));
  if (walls)
    for (std::size_t w = 0; w < walls->size(); ++w)
      add({walls->x[w], walls->y[w], walls->z[w]}, walls->volume[w], 0.5 * (q.h[i] + walls->h[w]));
  return out;
}

struct Shifted {
  std::vector<double> x, y, z;
  Eigen::Vector3d of(std::size_t i) const { return {x[i], y[i], z[i]}; }
};

Shifted shift(const Particles& q, const SurfacePlanes& planes = {}, const WallParticles* walls = nullptr,
              int grain_material = -1) {
  Numerics numerics;
  numerics.shifting = kCoefficient;
  FluidDynamics dynamics(numerics);
  if (grain_material >= 0) dynamics.set_grains(static_cast<std::uint8_t>(grain_material), 1e-4);
  NeighbourGrid grid;
  grid.build(q, 2.0 * q.h[0]);
  NeighbourGrid wall_grid;
  if (walls) wall_grid.build(walls->x.data(), walls->y.data(), walls->z.data(), walls->size(), 2.0 * q.h[0]);
  // C and grad C are the rates' sums (particle_shifting.cpp).
  Particles rated = q;
  dynamics.compute_rates(rated, grid, walls, walls ? &wall_grid : nullptr, walls ? 1 : 0, {});
  dynamics.compute_particle_shift(q, planes, kDt);
  return {dynamics.shift_x(), dynamics.shift_y(), dynamics.shift_z()};
}

double diffusion(const Particles& q, std::size_t i) {
  return kCoefficient * q.h[i] * std::hypot(q.vx[i], q.vy[i], q.vz[i]) * kDt;
}

TEST(ParticleShifting, AnOrderedLatticeIsNotShiftedInsideOrOnItsSurface) {
  const Particles q = moving_block();
  const Shifted s = shift(q);
  const std::size_t inside = nearest(q, 0.65e-3, 0.65e-3, 0.65e-3), top = nearest(q, 0.65e-3, 0.65e-3, 1.15e-3);
  EXPECT_LT(s.of(inside).norm(), kRoundOff * q.h[inside]);
  ASSERT_LT(concentration(q, top).c, FluidDynamics::kShiftFreeSurface);
  EXPECT_EQ(s.of(top).norm(), 0.0);
}

TEST(ParticleShifting, ADisplacedParticleMovesDownItsConcentrationGradientTowardItsSite) {
  Particles q = moving_block();
  const std::size_t i = nearest(q, 0.65e-3, 0.65e-3, 0.65e-3);
  q.x[i] += 0.2 * kSpacing;
  q.y[i] += 0.1 * kSpacing;
  const Concentration ref = concentration(q, i);
  ASSERT_GE(ref.c, FluidDynamics::kShiftInterior);
  const Eigen::Vector3d expected = -diffusion(q, i) * ref.gradient;
  const Eigen::Vector3d got = shift(q).of(i);
  EXPECT_LT((got - expected).norm(), kRoundOff * expected.norm());
  EXPECT_LT(got.x(), 0.0);  // back toward its site
  EXPECT_LT(got.y(), 0.0);
}

TEST(ParticleShifting, NearTheFreeSurfaceOnlyTheTangentialPartIsKept) {
  Particles q = moving_block();
  // A particle of the top layer (C = 0.77 on the lattice at h = 1.3
  // spacings) pushed a fifth of a spacing into the fluid and aside: C 0.85,
  // between the two thresholds.
  const std::size_t i = nearest(q, 0.65e-3, 0.65e-3, 1.15e-3);
  q.x[i] += 0.2 * kSpacing;
  q.z[i] -= 0.2 * kSpacing;
  const Concentration ref = concentration(q, i);
  ASSERT_GE(ref.c, FluidDynamics::kShiftFreeSurface);
  ASSERT_LT(ref.c, FluidDynamics::kShiftInterior);
  const Eigen::Vector3d n = ref.gradient.normalized();
  const Eigen::Vector3d full = -diffusion(q, i) * ref.gradient;
  const Eigen::Vector3d expected = full - full.dot(n) * n;
  const Eigen::Vector3d got = shift(q).of(i);
  // The shift along grad C has no part across it: what is left is round-off
  // of the shift whose normal part was removed, so that is the scale.
  ASSERT_GT(full.norm(), 0.0);
  EXPECT_LT((got - expected).norm(), kRoundOff * full.norm());
  EXPECT_LT(std::abs(got.dot(n)), kRoundOff * full.norm());
}

TEST(ParticleShifting, AParticleWithACoupledSurfacePlaneIsShiftedAlongThePlaneOnly) {
  Particles q = moving_block();
  q.surface_plane.assign(q.size(), -1);
  const std::size_t i = nearest(q, 0.65e-3, 0.65e-3, 0.05e-3);  // the bottom layer
  q.x[i] += 0.2 * kSpacing;
  q.z[i] += 0.1 * kSpacing;
  SurfacePlanes planes;
  const Eigen::Vector3d normal = Eigen::Vector3d(0.0, 0.6, 0.8);  // a tilted surface under it
  q.surface_plane[i] = static_cast<std::int32_t>(planes.add(Eigen::Vector3d(q.x[i], q.y[i], 0), normal, Eigen::Vector3d::Zero()));
  Eigen::Vector3d expected = -diffusion(q, i) * concentration(q, i).gradient;
  expected -= expected.dot(normal) * normal;
  const Eigen::Vector3d got = shift(q, planes).of(i);
  ASSERT_GT(expected.norm(), 0.0);
  EXPECT_LT((got - expected).norm(), kRoundOff * expected.norm());
  EXPECT_LT(std::abs(got.dot(normal)), kRoundOff * got.norm());
}

TEST(ParticleShifting, TheWallsDummiesCountSoAParticleAtAWallIsShiftedAsInside) {
  Particles q = moving_block();
  const WallParticles walls = make_wall_particles(
      {Wall{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.2e-3, 0, 0), Eigen::Vector3d(0, 1.2e-3, 0), kSpacing}}, 1.3,
      2.0 * q.h[0]);
  const std::size_t bottom = nearest(q, 0.65e-3, 0.65e-3, 0.05e-3);
  // Ordered, on the wall: full concentration, no shift (without the dummies
  // it would be a free surface).
  ASSERT_GE(concentration(q, bottom, &walls).c, FluidDynamics::kShiftInterior);
  ASSERT_LT(concentration(q, bottom).c, FluidDynamics::kShiftFreeSurface);
  EXPECT_LT(shift(q, {}, &walls).of(bottom).norm(), kRoundOff * q.h[bottom]);
  // Pushed toward the wall, it is shifted back up, by the full formula.
  q.z[bottom] -= 0.2 * kSpacing;
  const Eigen::Vector3d expected = -diffusion(q, bottom) * concentration(q, bottom, &walls).gradient;
  const Eigen::Vector3d got = shift(q, {}, &walls).of(bottom);
  EXPECT_GT(got.z(), 0.0);
  EXPECT_LT((got - expected).norm(), kRoundOff * expected.norm());
}

TEST(ParticleShifting, AGrainIsNeitherShiftedNorCountedAsWater) {
  Particles q = moving_block();
  const std::size_t grain = nearest(q, 0.65e-3, 0.65e-3, 0.65e-3);
  const std::size_t neighbour = nearest(q, 0.85e-3, 0.65e-3, 0.65e-3);
  q.material[grain] = kAbrasive;
  const Shifted s = shift(q, {}, nullptr, kAbrasive);
  EXPECT_EQ(s.of(grain).norm(), 0.0);
  const Eigen::Vector3d expected = -diffusion(q, neighbour) * concentration(q, neighbour, nullptr, grain).gradient;
  ASSERT_GT(expected.norm(), 0.0);  // the gap the grain leaves
  EXPECT_LT((s.of(neighbour) - expected).norm(), kRoundOff * expected.norm());
}

TEST(ParticleShifting, NoStepShiftsAParticleByMoreThanItsBound) {
  Particles q = moving_block();
  const std::size_t i = nearest(q, 0.65e-3, 0.65e-3, 0.65e-3);
  q.x[i] += 0.4 * kSpacing;
  for (double& v : q.vx) v = 1e5;  // a diffusion coefficient far beyond any step's
  const Eigen::Vector3d got = shift(q).of(i);
  EXPECT_NEAR(got.norm(), FluidDynamics::kMaxShiftPerStep * q.h[i], kRoundOff * q.h[i]);
  EXPECT_LT(got.x(), 0.0);
}

}  // namespace
}  // namespace awj::sph
