// SurfaceSupport::find (coupler/contact/surface_support.hpp): which particles
// get a tangent plane of the surface, and the plane they get.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "coupler/contact/surface_support.hpp"
#include "contact_test_meshes.hpp"

namespace awj::coupler {
namespace {

constexpr double kSide = 1e-3;   // face side, m
constexpr double kReach = 3e-4;  // the participant's support reach, m

// A flat 4 x 4 grid of faces in z = 0, outward normal +z, moving at `speed`.
SurfaceInterface flat_surface(const Eigen::Vector3d& velocity) {
  std::mt19937 rng(1);
  SurfaceInterface s = testing::make_grid_surface(4, 4, kSide, 0.0, 1e-3, 0.0, rng);
  for (std::size_t n = 0; n < s.node_count(); ++n) {
    s.vx[n] = velocity.x();
    s.vy[n] = velocity.y();
    s.vz[n] = velocity.z();
  }
  return s;
}

// Beyond the surface's rim (nearest to an edge) there is no plane: the
// tangent plane would turn around the rim from particle to particle.
TEST(SurfaceSupport, ParticlesInFrontWithinTheReachGetTheTangentPlaneAtTheirNearestPoint) {
  const Eigen::Vector3d w(1.0, -2.0, 0.5);
  const SurfaceInterface surface = flat_surface(w);
  ParticleInterface p;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  testing::add_particle(p, {1.3e-3, 2.6e-3, 0.5 * kReach}, zero, 1e-9, 5e-5);  // in front, within reach
  testing::add_particle(p, {1.3e-3, 2.6e-3, 1.5 * kReach}, zero, 1e-9, 5e-5);  // beyond the reach
  testing::add_particle(p, {2.2e-3, 1.1e-3, -1e-5}, zero, 1e-9, 5e-5);         // behind the surface
  testing::add_particle(p, {3.5e-3, 0.5e-3, 0.9 * kReach}, zero, 1e-9, 5e-5);  // in front, within reach
  testing::add_particle(p, {4e-3 + 0.5 * kReach, 1e-3, 0.5 * kReach}, zero, 1e-9, 5e-5);  // beyond the rim
  SurfaceSupport support;
  const SupportPlanes& planes = support.find(p, surface, kReach, SurfaceSupport::patch_radius(kReach));
  ASSERT_EQ(planes.size(), 2u);
  const std::size_t expected[] = {0, 3};
  for (std::size_t e = 0; e < 2; ++e) {
    const std::size_t i = expected[e];
    EXPECT_EQ(planes.particle[e], i);
    // Nearest point of a flat face: the particle's foot, normal +z.
    EXPECT_NEAR(planes.px[e], p.x[i], 1e-15);
    EXPECT_NEAR(planes.py[e], p.y[i], 1e-15);
    EXPECT_NEAR(planes.pz[e], 0.0, 1e-15);
    EXPECT_NEAR(planes.nz[e], 1.0, 1e-15);
    // The surface's velocity there, and shape functions that sum to 1.
    EXPECT_NEAR(planes.vx[e], w.x(), 1e-12);
    EXPECT_NEAR(planes.vy[e], w.y(), 1e-12);
    EXPECT_NEAR(planes.vz[e], w.z(), 1e-12);
    double sum = 0;
    for (std::uint32_t k = planes.first[e]; k < planes.first[e + 1]; ++k) sum += planes.share[k];
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

// Two rows of faces meeting along x = kSide: the floor z = 0 for x in
// [0, kSide] and a second row turned up by `degrees` about that line (90: an
// eroded pit's wall), each kSide deep in y.
SurfaceInterface kinked_surface(double degrees) {
  const double c = std::cos(degrees * M_PI / 180.0), s = std::sin(degrees * M_PI / 180.0);
  SurfaceInterface k;
  const double xs[3] = {0.0, kSide, kSide * (1.0 + c)}, zs[3] = {0.0, 0.0, kSide * s};
  for (int i = 0; i < 3; ++i)
    for (const double y : {0.0, kSide}) testing::add_node(k, {xs[i], y, zs[i]}, 1e-3);
  // Nodes 2 i (y = 0) and 2 i + 1 (y = kSide); counter-clockwise from above.
  k.faces.push_back({0, 2, 3, 1});
  k.faces.push_back({2, 4, 5, 3});
  return k;
}

// A plane mirrors the fluid across one face. Where another face that turns
// by more than 30 degrees lies within the reach (a pit's floor and wall),
// the mirror would leave that face unrepresented in the particle's kernel,
// and the particle gets no plane (it is held by the penalty contact); a
// gentle turn keeps it.
TEST(SurfaceSupport, NoPlaneWhereAFaceThatTurnsMoreThanThirtyDegreesIsWithinTheReach) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // Over the floor, 0.4 reach from the fold line and 0.3 reach above the
  // floor: nearest to the floor; the turned face is within the reach.
  const Eigen::Vector3d near_fold(kSide - 0.4 * kReach, 0.5 * kSide, 0.3 * kReach);
  // Over the floor, 1.5 reach from the fold line: the turned face is beyond
  // the reach whatever its angle.
  const Eigen::Vector3d far_from_fold(kSide - 1.5 * kReach, 0.5 * kSide, 0.3 * kReach);
  for (const double degrees : {90.0, 45.0, 20.0}) {
    ParticleInterface p;
    testing::add_particle(p, near_fold, zero, 1e-9, 5e-5);
    testing::add_particle(p, far_from_fold, zero, 1e-9, 5e-5);
    SurfaceSupport support;
    const SupportPlanes& planes = support.find(p, kinked_surface(degrees), kReach, 0.0);
    const bool crease = degrees > 30.0;
    ASSERT_EQ(planes.size(), crease ? 1u : 2u) << degrees << " deg";
    EXPECT_EQ(planes.particle.back(), 1u) << degrees << " deg";
    EXPECT_NEAR(planes.nz.back(), 1.0, 1e-12) << degrees << " deg";
  }
}

// A water lattice of spacing s over faces of s / 4 (the coarse AWJM case's
// 0.1275 mm lattice on its finest target is about that), every plane
// reporting the same impulse: spread over R = reach / 2 the surface takes a
// uniform load, where the shape functions of each plane's face made point
// loads (a node between particles took nothing). The reference is the sum of
// the patches' weights 1 - d^2 / R^2 over the lattice, which at R = 1.85 s
// on this node lattice varies by 3.5 % (kUniformLoad: with margin).
TEST(SurfaceSupport, AUniformLatticeOfPlanesLoadsAFinerSurfaceUniformlyAndKeepsItsMomentum) {
  constexpr double kSpacing = 1e-4;          // particle spacing s, m
  constexpr int kLattice = 12;               // particles per side
  constexpr int kFacesPerSpacing = 4;
  constexpr double kSupportReach = 3.7 * kSpacing;  // 2 h + r with h = 1.6 s, r = s / 2
  constexpr double kUniformLoad = 0.05;      // largest relative deviation of the interior load per area
  std::mt19937 rng(3);
  const int faces = kLattice * kFacesPerSpacing;
  const double side = kSpacing / kFacesPerSpacing;
  const SurfaceInterface surface = testing::make_grid_surface(faces, faces, side, 0.0, 1e-6, 0.0, rng);
  ParticleInterface p;
  for (int j = 0; j < kLattice; ++j)
    for (int i = 0; i < kLattice; ++i)
      testing::add_particle(p, {(i + 0.5) * kSpacing, (j + 0.5) * kSpacing, 0.5 * kSpacing}, Eigen::Vector3d::Zero(),
                            1e-9, 0.5 * kSpacing);
  SurfaceSupport support;
  const SupportPlanes& planes = support.find(p, surface, kSupportReach, SurfaceSupport::patch_radius(kSupportReach));
  ASSERT_EQ(planes.size(), p.size());
  std::vector<double> load(surface.node_count(), 0.0);
  double total = 0.0;
  for (std::size_t e = 0; e < planes.size(); ++e)
    for (std::uint32_t k = planes.first[e]; k < planes.first[e + 1]; ++k) {
      load[planes.node[k]] += planes.share[k];
      total += planes.share[k];
    }
  EXPECT_NEAR(total, double(planes.size()), 1e-9);  // each plane's impulse, whole
  // Nodes at least R + s from the lattice's edge take every patch that
  // would cover them on an endless lattice; all have the same area.
  const double margin = 0.5 * kSupportReach + kSpacing, far = kLattice * kSpacing - margin;
  std::vector<double> interior;
  for (std::size_t n = 0; n < surface.node_count(); ++n)
    if (surface.x[n] > margin && surface.x[n] < far && surface.y[n] > margin && surface.y[n] < far)
      interior.push_back(load[n]);
  ASSERT_GT(interior.size(), 100u);
  double mean = 0.0;
  for (double l : interior) mean += l / interior.size();
  for (double l : interior) EXPECT_NEAR(l / mean, 1.0, kUniformLoad);
  // Without spreading (patch radius 0), each plane's face's four corners.
  const SupportPlanes& point_loads = support.find(p, surface, kSupportReach, 0.0);
  ASSERT_EQ(point_loads.size(), p.size());
  for (std::size_t e = 0; e < point_loads.size(); ++e) EXPECT_EQ(point_loads.first[e + 1] - point_loads.first[e], 4u);
}

TEST(SurfaceSupport, NoReachOrNoFacesGiveNoPlanes) {
  const SurfaceInterface surface = flat_surface(Eigen::Vector3d::Zero());
  ParticleInterface p;
  testing::add_particle(p, {1e-3, 1e-3, 1e-4}, Eigen::Vector3d::Zero(), 1e-9, 5e-5);
  SurfaceSupport support;
  EXPECT_EQ(support.find(p, surface, 0.0, 0.0).size(), 0u);
  EXPECT_EQ(support.find(p, SurfaceInterface{}, kReach, 0.0).size(), 0u);
  EXPECT_EQ(support.find(p, surface, kReach, SurfaceSupport::patch_radius(kReach)).size(), 1u);
}

}  // namespace
}  // namespace awj::coupler
