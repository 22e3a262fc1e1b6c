// The stiffness mass of a particle's contact (ContactParameters::
// solid_particle_mass and fluid_particle_mass, the case's
// coupling.contact.solid_stiffness_mass and stiffness_mass): with
// PARTICLE_MASS the base stiffness is k0 = s m_p / dt^2 whatever the face
// nodes weigh; a grain's window bound is then that of the patch its reaction
// is spread over, water's that of its face.
//
// References (docs/protocol.md, "Contact stiffness"): the spring's force and
// tangent are penalty_spring(k0, 1.5 r, p); the bound is
// (sqrt(1 + zeta^2) - zeta) sqrt(mu / k_t), mu = m_p M / (m_p + M), with M the
// face's mass at the point, 1 / sum N_a^2 / m_a (one node's mass over a
// node), or the patch's, 1 / sum w_n^2 / m_n with the documented weights
// w_n ~ 1 - |x_n - c|^2 / r^2 (equal nodal areas inside a uniform grid).
// Every expected value is a closed form: tolerance round-off, 1e-12.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "contact_test_meshes.hpp"
#include "coupler/contact/penalty_contact.hpp"
#include "coupler/contact/penalty_spring.hpp"

namespace awj::coupler {
namespace {

using testing::add_particle;
using testing::make_grid_surface;

constexpr double kSpacing = 0.01, kRadius = 0.05, kDepth = 0.01, kWindow = 1e-4;
constexpr double kGrainMass = 1e-3, kScale = 0.1;
constexpr double kTol = 1e-12;

SurfaceInterface grid(double node_mass) {
  std::mt19937 rng(1);
  return make_grid_surface(40, 40, kSpacing, 0.0, node_mass, 0.0, rng);
}

// A grain at rest pressed kDepth into the grid over its node at (0.2, 0.2).
ParticleInterface pressed(bool solid) {
  ParticleInterface p;
  add_particle(p, {0.2, 0.2, kRadius - kDepth}, Eigen::Vector3d::Zero(), kGrainMass, kRadius);
  p.solid.assign(1, solid ? 1 : 0);
  return p;
}

ContactParameters parameters(bool particle_mass) {
  ContactParameters c{kScale, 0.0, 0.0};
  c.spread_reaction = true;
  c.solid_particle_mass = particle_mass;
  return c;
}

double expected_force(double stiffness_mass) {
  return penalty_spring(kScale * stiffness_mass / (kWindow * kWindow), 1.5 * kRadius, kDepth).force;
}

TEST(StiffnessMass, WithTheParticleMassAGrainsForceDoesNotFollowItsFaceNodesMass) {
  // Nodes lighter than the grain, then 3.375 times lighter again (a target
  // refined 1.5 times): the same force with PARTICLE_MASS, the nodes' mass
  // and its ratio with SMALLER_MASS.
  for (const double node_mass : {1e-5, 1e-5 / 3.375}) {
    PenaltyContact contact;
    const double with_particle = contact.compute(pressed(true), grid(node_mass), parameters(true), kWindow).particle_fz[0];
    EXPECT_NEAR(with_particle, expected_force(kGrainMass), kTol * expected_force(kGrainMass));
    const double with_smaller = contact.compute(pressed(true), grid(node_mass), parameters(false), kWindow).particle_fz[0];
    EXPECT_NEAR(with_smaller, expected_force(node_mass), kTol * expected_force(node_mass));
  }
}

TEST(StiffnessMass, AFluidParticleFollowsItsOwnSwitchAndItsFacesBound) {
  // The solid switch leaves water at the smaller mass; the fluid switch
  // gives it its own, with the window bound of its face (over a node, that
  // node's mass), not of its patch.
  const double node_mass = 1e-5;
  PenaltyContact contact;
  const double fz = contact.compute(pressed(false), grid(node_mass), parameters(true), kWindow).particle_fz[0];
  EXPECT_NEAR(fz, expected_force(node_mass), kTol * expected_force(node_mass));
  ContactParameters fluid = parameters(false);
  fluid.fluid_particle_mass = true;
  const ContactResult& r = contact.compute(pressed(false), grid(node_mass), fluid, kWindow);
  EXPECT_NEAR(r.particle_fz[0], expected_force(kGrainMass), kTol * expected_force(kGrainMass));
  const double k0 = kScale * kGrainMass / (kWindow * kWindow);
  const double tangent = penalty_spring(k0, 1.5 * kRadius, kDepth).tangent;
  const double bound = std::sqrt(kGrainMass * node_mass / (kGrainMass + node_mass) / tangent);
  EXPECT_NEAR(r.stiffness_time, bound, kTol * bound);
}

TEST(StiffnessMass, WithTheParticleMassTheWindowBoundIsThePatchsMobility) {
  const double node_mass = 1e-5;
  double sum = 0.0, sum_squares = 0.0;  // of the unnormalised weights 1 - rho^2 within the radius
  for (int j = -5; j <= 5; ++j)
    for (int i = -5; i <= 5; ++i) {
      const double rho2 = (i * i + j * j) * kSpacing * kSpacing / (kRadius * kRadius);
      if (rho2 < 1.0) sum += 1.0 - rho2, sum_squares += (1.0 - rho2) * (1.0 - rho2);
    }
  const double patch_mass = node_mass * sum * sum / sum_squares;  // 1 / sum (w/sum)^2 / m
  const double k0 = kScale * kGrainMass / (kWindow * kWindow);
  const double tangent = penalty_spring(k0, 1.5 * kRadius, kDepth).tangent;
  const auto bound = [&](double mass) { return std::sqrt(kGrainMass * mass / (kGrainMass + mass) / tangent); };
  ASSERT_GT(patch_mass, 20 * node_mass);  // about 80 nodes: the bound is several times longer

  PenaltyContact contact;
  EXPECT_NEAR(contact.compute(pressed(true), grid(node_mass), parameters(true), kWindow).stiffness_time,
              bound(patch_mass), kTol * bound(patch_mass));
  // Without spreading, the face's: over a node, that node's mass.
  ContactParameters point = parameters(true);
  point.spread_reaction = false;
  EXPECT_NEAR(contact.compute(pressed(true), grid(node_mass), point, kWindow).stiffness_time, bound(node_mass),
              kTol * bound(node_mass));
}

}  // namespace
}  // namespace awj::coupler
