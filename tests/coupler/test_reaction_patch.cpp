// The reaction of a particle larger than its faces, spread over the nodes
// under it (coupler/contact/reaction_patch.hpp), through PenaltyContact.
//
// Reference: the documented weights w_n = A_n (1 - |x_n - c|^2 / r^2), summed
// to 1 over the nodes within r that face the particle. On a flat grid with
// the particle over a node, the loaded nodes are the lattice points within r
// (a count), the weights sum to one (momentum: the node forces are minus the
// particle's force to 1e-12) and their centre is the contact point (by
// symmetry, to 1e-12 of the grid's size).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "contact_test_meshes.hpp"
#include "coupler/contact/penalty_contact.hpp"

namespace awj::coupler {
namespace {

using testing::add_particle;
using testing::make_grid_surface;

constexpr double kSpacing = 0.01, kRadius = 0.05, kDepth = 0.01;

SurfaceInterface flat_grid() {
  std::mt19937 rng(1);
  return make_grid_surface(40, 40, kSpacing, 0.0, 1.0, 0.0, rng);
}

// One particle pressed kDepth into the grid over the node at (0.2, 0.2).
ParticleInterface pressed_particle() {
  ParticleInterface p;
  add_particle(p, {0.2, 0.2, kRadius - kDepth}, Eigen::Vector3d::Zero(), 1e-3, kRadius);
  return p;
}

ContactParameters spreading() {
  ContactParameters c{0.1, 0.0, 0.0};
  c.spread_reaction = true;
  return c;
}

// The nodes the reaction loaded (more than 1e-9 of the particle's normal
// force fz), those within `reach` of (x, y) on the grid, and the sum of the
// nodes' normal forces.
struct Loaded {
  int loaded = 0, within = 0;
  double sum = 0;
};
Loaded loaded_nodes(const SurfaceInterface& surface, const ContactResult& r, double x, double y, double reach) {
  Loaded out;
  const double fz = r.particle_fz[0];
  for (std::size_t n = 0; n < surface.node_count(); ++n) {
    out.within += std::hypot(surface.x[n] - x, surface.y[n] - y) < reach * (1 - 1e-9);
    out.loaded += std::abs(r.node_fz[n]) > 1e-9 * fz;
    out.sum += r.node_fz[n];
  }
  return out;
}

TEST(ReactionPatch, ASpreadReactionLoadsTheNodesWithinTheRadiusAndKeepsMomentumAndCentre) {
  const SurfaceInterface surface = flat_grid();
  const ParticleInterface particle = pressed_particle();
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particle, surface, spreading(), 1e-4);
  ASSERT_EQ(r.active_pairs, 1);
  const Eigen::Vector3d f(r.particle_fx[0], r.particle_fy[0], r.particle_fz[0]);
  ASSERT_GT(f.z(), 0.0);
  int loaded = 0, within = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < surface.node_count(); ++n) {
    const Eigen::Vector3d x(surface.x[n], surface.y[n], surface.z[n]);
    const Eigen::Vector3d fn(r.node_fx[n], r.node_fy[n], r.node_fz[n]);
    within += (x - Eigen::Vector3d(0.2, 0.2, 0.0)).norm() < kRadius * (1 - 1e-9);
    loaded += fn.norm() > 1e-9 * f.norm();  // the rim's nodes, at r to round-off, take ~1e-16 of it
    sum += fn;
    moment += fn.z() * x;
  }
  EXPECT_EQ(loaded, within);
  EXPECT_GT(loaded, 60);  // about pi (r / h)^2 = 79 lattice points, less the rim
  EXPECT_LT((sum + f).norm(), 1e-12 * f.norm());
  EXPECT_NEAR(moment.x() / sum.z(), 0.2, 1e-12 * 0.4);
  EXPECT_NEAR(moment.y() / sum.z(), 0.2, 1e-12 * 0.4);
  // The node under the centre takes the largest share, 1 / sum_n (1 - rho_n^2) of it.
  double weights = 0;
  for (std::size_t n = 0; n < surface.node_count(); ++n) {
    const double rho2 = (std::pow(surface.x[n] - 0.2, 2) + std::pow(surface.y[n] - 0.2, 2)) / (kRadius * kRadius);
    if (rho2 < 1 - 1e-9) weights += 1 - rho2;
  }
  const std::size_t centre = 20 * 41 + 20;
  EXPECT_NEAR(-r.node_fz[centre] / f.z(), 1.0 / weights, 1e-12);
}

// Supported water's springs start at half the radius it was sent with; its
// reaction still covers the radius sent (reaction_radius_scale 2), not the
// quarter of that area that the spring's radius would give.
TEST(ReactionPatch, AContactRadiusHalfThePatchesLoadsTheNodesWithinTheScaledRadius) {
  const SurfaceInterface surface = flat_grid();
  ParticleInterface p;
  add_particle(p, {0.2, 0.2, 0.5 * (kRadius - kDepth)}, Eigen::Vector3d::Zero(), 1e-3, 0.5 * kRadius);
  ContactParameters c = spreading();
  c.reaction_radius_scale = 2.0;
  PenaltyContact contact;
  const ContactResult& r = contact.compute(p, surface, c, 1e-4);
  ASSERT_EQ(r.active_pairs, 1);
  const double fz = r.particle_fz[0];
  ASSERT_GT(fz, 0.0);
  const Loaded nodes = loaded_nodes(surface, r, 0.2, 0.2, kRadius);
  EXPECT_EQ(nodes.loaded, nodes.within);
  EXPECT_NEAR(nodes.sum, -fz, 1e-12 * fz);
  c.reaction_radius_scale = 2.5;  // outside the accepted [1, 2]
  EXPECT_THROW(contact.compute(p, surface, c, 1e-4), std::invalid_argument);
}

// The nodes a patch loads do not depend on where the point falls in the
// face hash's cells: with the contact radius half the patch's and with a
// fluid patch twice the particle's radius, a particle moved across a cell
// in steps of 0.37 grid spacings loads every node within the patch radius
// (the hash's faces reach every point within that radius of them).
TEST(ReactionPatch, EveryNodeWithinThePatchIsLoadedWhereverThePointFallsInTheHashCells) {
  const SurfaceInterface surface = flat_grid();
  for (int k = 0; k < 14; ++k) {
    const double x = 0.2 + 0.37 * kSpacing * k, y = 0.2 + 0.23 * kSpacing * k;
    for (const bool fluid_patch : {false, true}) {
      ParticleInterface p;
      const double radius = fluid_patch ? kRadius : 0.5 * kRadius;
      add_particle(p, {x, y, radius - 0.5 * kDepth}, Eigen::Vector3d::Zero(), 1e-3, radius);
      ContactParameters c = spreading();
      if (fluid_patch) c.fluid_patch_radius = 2.0 * kRadius;
      else c.reaction_radius_scale = 2.0;
      const double reach = fluid_patch ? 2.0 * kRadius : kRadius;
      PenaltyContact contact;
      const ContactResult& r = contact.compute(p, surface, c, 1e-4);
      ASSERT_EQ(r.active_pairs, 1);
      ASSERT_GT(r.particle_fz[0], 0.0);
      const Loaded nodes = loaded_nodes(surface, r, x, y, reach);
      EXPECT_EQ(nodes.loaded, nodes.within)
          << (fluid_patch ? "fluid patch" : "scaled radius") << " at x = " << x << ", y = " << y;
    }
  }
}

// With surface support a fluid particle's reaction covers the support's
// patch radius (the fluid is resolved at the kernel's scale), a solid
// grain's its own radius.
TEST(ReactionPatch, AFluidParticleCoversTheFluidPatchRadiusAndASolidOneItsOwn) {
  const SurfaceInterface surface = flat_grid();
  constexpr double kPatch = 2.0 * kRadius;
  for (const bool solid : {false, true}) {
    ParticleInterface p = pressed_particle();
    p.solid.assign(1, solid ? 1 : 0);
    ContactParameters c = spreading();
    c.fluid_patch_radius = kPatch;
    PenaltyContact contact;
    const ContactResult& r = contact.compute(p, surface, c, 1e-4);
    ASSERT_EQ(r.active_pairs, 1);
    const double fz = r.particle_fz[0];
    const Loaded nodes = loaded_nodes(surface, r, 0.2, 0.2, solid ? kRadius : kPatch);
    EXPECT_EQ(nodes.loaded, nodes.within) << (solid ? "solid" : "fluid");
    EXPECT_NEAR(nodes.sum, -fz, 1e-12 * fz);
  }
}

TEST(ReactionPatch, FacesAsLargeAsTheParticleKeepTheShapeFunctions) {
  // A face of 0.04 is not smaller than r / 1.5 = 0.033: the four corners of
  // the contact face take it all, bitwise as without spreading.
  std::mt19937 rng(1);
  const SurfaceInterface coarse = make_grid_surface(10, 10, 0.04, 0.0, 1.0, 0.0, rng);
  ParticleInterface p;
  add_particle(p, {0.21, 0.19, kRadius - kDepth}, Eigen::Vector3d::Zero(), 1e-3, kRadius);
  PenaltyContact spread, plain;
  const ContactResult& a = spread.compute(p, coarse, spreading(), 1e-4);
  const ContactResult& b = plain.compute(p, coarse, {0.1, 0.0, 0.0}, 1e-4);
  ASSERT_EQ(a.active_pairs, 1);
  EXPECT_EQ(a.node_fz, b.node_fz);
  int loaded = 0;
  for (double fz : a.node_fz) loaded += fz != 0;
  EXPECT_EQ(loaded, 4);
}

TEST(ReactionPatch, TheFarSideOfAThinPlateTakesNothing) {
  // A second grid 0.02 below, facing down (a plate thinner than the 0.05
  // radius): its nodes are within r of the contact point but face away.
  SurfaceInterface plate = flat_grid();
  const std::size_t top = plate.node_count();
  for (std::size_t n = 0; n < top; ++n) {
    plate.x.push_back(plate.x[n]); plate.y.push_back(plate.y[n]); plate.z.push_back(-0.02);
    plate.vx.push_back(0); plate.vy.push_back(0); plate.vz.push_back(0);
    plate.mass.push_back(1.0);
  }
  const std::size_t faces = plate.faces.size();
  for (std::size_t f = 0; f < faces; ++f) {
    const auto q = plate.faces[f];
    const int o = static_cast<int>(top);
    plate.faces.push_back({q[0] + o, q[3] + o, q[2] + o, q[1] + o});  // reversed: normal -z
  }
  PenaltyContact contact;
  const ContactResult& r = contact.compute(pressed_particle(), plate, spreading(), 1e-4);
  ASSERT_EQ(r.active_pairs, 1);
  double bottom = 0;
  for (std::size_t n = top; n < plate.node_count(); ++n) bottom += std::abs(r.node_fz[n]);
  EXPECT_EQ(bottom, 0.0);
  EXPECT_LT(std::abs(r.total_force_on_surface.z() + r.particle_fz[0]), 1e-12 * r.particle_fz[0]);
}

}  // namespace
}  // namespace awj::coupler
