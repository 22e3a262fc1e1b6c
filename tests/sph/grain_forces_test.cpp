// Abrasive grains carried by the water (sph_solver/grain_forces.cpp): the
// forces of a dilute suspension on a point grain, with their reaction on the
// water, and the jet columns that carry grains (jet_generator.cpp).
//
// References and tolerances:
// - quadratic drag (C_D = 0.44 above Re = 1000, Clift, Grace & Weber 1978):
//   a grain shot at v0 through still water has v(t) = v0 / (1 + k v0 t) and
//   x(t) = ln(1 + k v0 t) / k, k = 3 rho_w C_D / (4 rho_p d). Tolerance
//   kDragTolerance = 2 %: the water's SPH density at the grain is the
//   lattice's kernel sum, within 1 % of rho_w for the cubic spline at
//   h = 1.3 s, and the water the grain drags along moves at about 1 % of its
//   slip (its momentum m_g dv shared by the kernel's 1e-6 kg);
// - pressure gradient: a grain at rest in water at rest feels -V_g grad p
//   (Maxey & Riley 1983), grad p of the EOS over the imposed density field.
//   Tolerance 2 %: the SPH gradient's first moment on the lattice is within
//   1 % of the identity at h = 1.3 s;
// - the interphase forces are equal and opposite and their work becomes heat:
//   momentum to round-off, kinetic plus internal energy to the integrator's
//   error, below kEnergyTolerance = 1e-4 of the grain's kinetic energy.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sph_solver/jet_generator.hpp"
#include "sph_solver/jet_inlet.hpp"
#include "sph_solver/material_eos.hpp"
#include "sph_solver/solver.hpp"

namespace awj::sph {
namespace {

constexpr double kGrainDiameter = 0.18e-3;  // #80 garnet, the paper's abrasive
constexpr double kGrainDensity = 4100.0;
constexpr double kSpacing = 0.25e-3;
constexpr double kDragTolerance = 0.02;
constexpr double kGradientTolerance = 0.02;
constexpr double kEnergyTolerance = 1e-4;

const double kGrainVolume = std::numbers::pi * std::pow(kGrainDiameter, 3) / 6.0;

Config water_with_grains(const Eigen::Vector3d& hi, double diameter = kGrainDiameter) {
  Config config;
  FluidMaterial grain = abrasive_material();
  grain.grain_diameter = diameter;
  config.materials.push_back(grain);
  config.blocks.push_back(FluidBlock{Eigen::Vector3d::Zero(), hi, kSpacing});
  return config;
}

// Appends one grain at x moving at v; the rates are recomputed with it.
std::size_t add_grain(Solver& solver, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                      double diameter = kGrainDiameter) {
  Particles& q = solver.particles_mutable();
  const std::size_t g = q.size();
  q.resize(g + 1);
  q.id[g] = static_cast<std::int64_t>(g);
  q.material[g] = kAbrasive;
  q.x[g] = x.x(); q.y[g] = x.y(); q.z[g] = x.z();
  q.vx[g] = v.x(); q.vy[g] = v.y(); q.vz[g] = v.z();
  q.rho[g] = kGrainDensity;
  q.mass[g] = kGrainDensity * std::numbers::pi * std::pow(diameter, 3) / 6.0;
  q.h[g] = q.h0[g] = solver.config().numerics.h_over_spacing * kSpacing;
  q.radius[g] = 0.5 * diameter;
  solver.recompute_rates();
  return g;
}

double total_energy(const Solver& s) { return s.kinetic_energy() + s.internal_energy(); }

TEST(GrainForces, AGrainShotThroughStillWaterSlowsByQuadraticDrag) {
  Solver solver(water_with_grains({8e-3, 3e-3, 3e-3}));
  const double v0 = 100.0;  // Re = 1.8e4: C_D = 0.44 until the grain is below 6 m/s
  const std::size_t g = add_grain(solver, {1e-3, 1.5e-3, 1.5e-3}, {v0, 0, 0});
  const Eigen::Vector3d p0 = solver.momentum();
  const double e0 = total_energy(solver);
  const double k = 3.0 * 1000.0 * 0.44 / (4.0 * kGrainDensity * kGrainDiameter);
  const double t_end = 1.0 / (k * v0);  // the analytic speed has halved
  solver.advance_to(t_end);
  const Particles& q = solver.particles();
  const double v = q.vx[g], x = q.x[g] - 1e-3;
  const double v_expected = v0 / (1.0 + k * v0 * t_end), x_expected = std::log(1.0 + k * v0 * t_end) / k;
  std::printf("grain after %.3g us: v %.4g m/s (analytic %.4g), path %.4g mm (analytic %.4g)\n", 1e6 * t_end, v,
              v_expected, 1e3 * x, 1e3 * x_expected);
  EXPECT_NEAR(v / v_expected, 1.0, kDragTolerance);
  EXPECT_NEAR(x / x_expected, 1.0, kDragTolerance);
  // The water took what the grain lost, and the drag's work is its heat.
  const double grain_momentum = q.mass[g] * v0;
  EXPECT_LT((solver.momentum() - p0).norm(), 1e-10 * grain_momentum);
  const double grain_energy = 0.5 * q.mass[g] * v0 * v0;
  EXPECT_LT(std::abs(total_energy(solver) - e0), kEnergyTolerance * grain_energy);
  EXPECT_GT(solver.internal_energy(), 0.5 * grain_energy);  // (1 - 1/4) of it, less what the water's motion holds
}

TEST(GrainForces, AGrainAtRestInAPressureGradientFeelsMinusItsVolumeTimesTheGradient) {
  Solver solver(water_with_grains({3e-3, 3e-3, 3e-3}));
  // rho = rho0 (1 + c0 + c1 (z - zc) / L): p rises along z, and stays positive.
  const double c0 = 1e-3, c1 = 1e-4, zc = 1.5e-3, length = 3e-3;
  auto density = [&](double z) { return 1000.0 * (1.0 + c0 + c1 * (z - zc) / length); };
  Particles& q = solver.particles_mutable();
  for (std::size_t i = 0; i < q.size(); ++i) q.rho[i] = density(q.z[i]);
  const std::size_t g = add_grain(solver, {1.5e-3, 1.5e-3, zc}, {0, 0, 0});
  const MaterialEos water(solver.config().water());
  const double dz = 1e-6;
  const double gradient = (water.evaluate(density(zc + dz), 0).pressure - water.evaluate(density(zc - dz), 0).pressure) / (2 * dz);
  const Particles& p = solver.particles();
  const double expected = -kGrainVolume * gradient / p.mass[g];
  std::printf("grain acceleration %.5g m/s^2 (-V grad p / m: %.5g)\n", p.az[g], expected);
  EXPECT_NEAR(p.az[g] / expected, 1.0, kGradientTolerance);
  EXPECT_LT(std::hypot(p.ax[g], p.ay[g]), kGradientTolerance * std::abs(expected));
  // The water takes the opposite force: the rates conserve momentum.
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), scale = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    force += p.mass[i] * Eigen::Vector3d(p.ax[i], p.ay[i], p.az[i]);
    scale += p.mass[i] * Eigen::Vector3d(p.ax[i], p.ay[i], p.az[i]).cwiseAbs();
  }
  EXPECT_LT(force.norm(), 1e-12 * scale.norm());
}

TEST(GrainForces, GrainsAtRestInWaterAtRestChangeNoWaterRateAndSetNoTimeStep) {
  Solver alone(water_with_grains({2e-3, 2e-3, 2e-3}));
  for (double& rho : alone.particles_mutable().rho) rho *= 1.001;  // a pressure, for rates to compare
  alone.recompute_rates();
  Solver with(alone.config());
  for (double& rho : with.particles_mutable().rho) rho *= 1.001;
  const std::size_t water = with.particles().size();
  add_grain(with, {1.0e-3, 1.0e-3, 1.0e-3}, {0, 0, 0});
  add_grain(with, {0.6e-3, 1.3e-3, 0.9e-3}, {0, 0, 0});
  const Particles& a = alone.particles();
  const Particles& b = with.particles();
  double largest = 0, difference = 0;
  for (std::size_t i = 0; i < water; ++i) {
    largest = std::max(largest, std::hypot(a.ax[i], a.ay[i], a.az[i]));
    difference = std::max(difference, std::hypot(a.ax[i] - b.ax[i], a.ay[i] - b.ay[i], a.az[i] - b.az[i]));
    ASSERT_NEAR(b.drho_dt[i], a.drho_dt[i], 1e-9 * std::abs(a.drho_dt[i]) + 1e-12);
  }
  ASSERT_GT(largest, 0);
  EXPECT_LT(difference, 1e-12 * largest);
  // The garnet's 9030 m/s (Wang et al. 2010) sets no step: a grain has no sound speed.
  EXPECT_EQ(b.c[water], 0.0);
  EXPECT_NEAR(with.stable_dt() / alone.stable_dt(), 1.0, 1e-12);
}

TEST(GrainForces, TheStepResolvesTheDragRelaxationOfASmallFastGrain) {
  // Reference: explicit drag is stable for dt < 2 tau, tau = m_g / (1/2
  // rho_w C_D A |w|) the slip's relaxation time (1.2e-7 s for a 10 um
  // garnet grain at 1000 m/s, C_D = 0.44 at Re = 1e4), shorter than the
  // water's own step: the stable step is at most cfl tau, within the 2 % of
  // the water's SPH density at the grain.
  const double d = 1e-5, slip = 1000.0;
  Solver solver(water_with_grains({3e-3, 3e-3, 3e-3}, d));
  const double water_step = solver.stable_dt();
  const std::size_t g = add_grain(solver, {1.5e-3, 1.5e-3, 1.5e-3}, {slip, 0, 0}, d);
  const double tau = solver.particles().mass[g] / (0.5 * 1000.0 * 0.44 * 0.25 * std::numbers::pi * d * d * slip);
  const double cfl = solver.config().numerics.cfl;
  ASSERT_LT(cfl * tau, water_step);
  EXPECT_NEAR(solver.stable_dt() / (cfl * tau), 1.0, kDragTolerance);
}

TEST(GrainColumn, CarriesTheAbrasiveVolumeFractionAsGrainsInsideTheColumn) {
  Config config = water_with_grains({1e-3, 1e-3, 1e-3});
  config.blocks.clear();
  const double phi = 0.05, diameter = 1.0e-3, length = 4e-3;
  config.jets.push_back(JetColumn{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), diameter, length, 300.0, kSpacing, phi});
  const Particles q = generate_initial_particles(config);
  const double column = std::numbers::pi * 0.25 * diameter * diameter * length;
  double water_mass = 0, grain_mass = 0;
  std::size_t grains = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.material[i] == kWater) {
      water_mass += q.mass[i];
      continue;
    }
    ++grains;
    grain_mass += q.mass[i];
    EXPECT_LE(std::hypot(q.x[i], q.y[i]), 0.5 * diameter);
    EXPECT_GE(q.z[i], 0.0);  // behind the tip, against the flow
    EXPECT_LE(q.z[i], length);
    EXPECT_DOUBLE_EQ(q.radius[i], 0.5 * kGrainDiameter);
    EXPECT_DOUBLE_EQ(q.vz[i], -300.0);
  }
  EXPECT_EQ(grains, static_cast<std::size_t>(std::llround(phi * column / kGrainVolume)));
  EXPECT_NEAR(grain_mass, grains * kGrainDensity * kGrainVolume, 1e-12 * grain_mass);
  EXPECT_NEAR(water_mass, (1 - phi) * 1000.0 * column, 1e-12 * water_mass);
  // The same seed, the same grains.
  EXPECT_EQ(generate_initial_particles(config).x, q.x);
}

TEST(GrainInlet, EmitsTheAbrasiveMassFlowAsGrainsInsideTheJet) {
  // Reference: mass conservation. After t the inlet has emitted the water
  // flow's m_w t within one layer and round(m_a (k + 1) T / m_g) grains after
  // layer k, so m_a t within one grain and one layer's worth.
  Config config = water_with_grains({1e-3, 1e-3, 1e-3});
  config.blocks.clear();
  const double water_flow = 0.02, abrasive_flow = 0.002, speed = 300.0, diameter = 1e-3;
  config.inlets.push_back(JetInlet{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), diameter, speed, kSpacing,
                                   water_flow, abrasive_flow});
  InletEmitter inlet(config.inlets[0], config, 7);
  Particles q;
  std::int64_t next = 0;
  const double t = 1e-3;  // 1200 layers, 160 grains
  inlet.emit(t, q, next);
  double water = 0, grains = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.material[i] == kWater) {
      water += q.mass[i];
      continue;
    }
    grains += q.mass[i];
    EXPECT_LE(std::hypot(q.x[i], q.y[i]), 0.5 * diameter);
    EXPECT_DOUBLE_EQ(q.vz[i], -speed);
    EXPECT_DOUBLE_EQ(q.radius[i], 0.5 * kGrainDiameter);
  }
  const double period = kSpacing / speed, layers = static_cast<double>(inlet.layers_emitted());
  const double grain_mass = kGrainDensity * kGrainVolume;
  EXPECT_NEAR(water, water_flow * layers * period, 1e-12 * water);
  EXPECT_EQ(inlet.grains_emitted(), static_cast<std::uint64_t>(std::llround(abrasive_flow * layers * period / grain_mass)));
  EXPECT_NEAR(grains, abrasive_flow * t, grain_mass + abrasive_flow * period);
  EXPECT_GT(inlet.grains_emitted(), 100u);
}

TEST(GrainColumn, TheConfigurationRefusesWhatGrainsCannotDo) {
  Config base = water_with_grains({1e-3, 1e-3, 1e-3});
  base.blocks.clear();
  base.jets.push_back(JetColumn{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), 1e-3, 2e-3, 300.0, kSpacing, 0.05});
  EXPECT_NO_THROW(validate_config(base));
  Config fine = base;  // h = 1.3 x 0.1 mm is smaller than the 0.18 mm grain
  fine.jets[0].spacing = 0.1e-3;
  EXPECT_THROW(validate_config(fine), std::invalid_argument);
  Config walls = base;
  walls.walls.push_back(Wall{Eigen::Vector3d(-1e-3, -1e-3, -3e-3), Eigen::Vector3d(2e-3, 0, 0), Eigen::Vector3d(0, 2e-3, 0), kSpacing});
  EXPECT_THROW(validate_config(walls), std::invalid_argument);
  Config inlet = base;  // an inlet finer than the grains
  inlet.inlets.push_back(JetInlet{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), 1e-3, 300.0, 0.1e-3, 0.01, 0.001});
  EXPECT_THROW(validate_config(inlet), std::invalid_argument);
  Config xsph = base;
  xsph.numerics.xsph = 0.5;
  EXPECT_THROW(validate_config(xsph), std::invalid_argument);
}

}  // namespace
}  // namespace awj::sph
