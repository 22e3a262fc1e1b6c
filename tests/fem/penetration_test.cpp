// Depth of penetration (fem_solver/penetration.hpp) on a flat box of 4 x 4 x 3
// cubes of h = 1 mm: every reference is exact geometry (planar faces), so the
// tolerance is round-off, 1e-12 h.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "fem_solver/box_mesher.hpp"
#include "fem_solver/penetration.hpp"
#include "fem_solver/surface.hpp"

namespace awj::fem {
namespace {

constexpr double kH = 1e-3;  // element size (m)
constexpr int kNx = 4, kNy = 4, kNz = 3;
constexpr double kTop = kNz * kH;  // original top surface z = 3 mm
const Eigen::Vector3d kDown(0, 0, -1);

struct Target {
  Mesh mesh;
  Nodes nodes;
  std::vector<unsigned char> eroded;
  std::vector<std::array<int, 4>> faces() const { return exterior_faces(mesh.elements, &eroded); }
};

Target flat_box() {
  BoxMeshSpec spec;
  spec.x = {0.0, kNx * kH, kNx};
  spec.y = {0.0, kNy * kH, kNy};
  spec.z = {0.0, kTop, kNz};
  Target b{build_box_mesh(spec), {}, {}};
  b.nodes.resize(b.mesh.num_nodes());
  b.nodes.x = b.nodes.x0 = b.mesh.x;
  b.nodes.y = b.nodes.y0 = b.mesh.y;
  b.nodes.z = b.nodes.z0 = b.mesh.z;
  b.eroded.assign(b.mesh.elements.size(), 0);
  return b;
}

// Nodes and hexes numbered x fastest, then y, then z (box_mesher.hpp).
int node(int i, int j, int k) { return i + (kNx + 1) * (j + (kNy + 1) * k); }
int element(int i, int j, int k) { return i + kNx * (j + kNy * k); }

double depth(const Target& b, const Eigen::Vector3d& entry, const Eigen::Vector3d& d = kDown) {
  return depth_along_line(b.nodes, b.faces(), entry, d, through_depth(b.nodes, entry, d));
}

TEST(PenetrationDepth, FlatTopIsZeroInAFaceOnAnEdgeAndOnANode) {
  const double tol = 1e-12 * kH;  // reference: the line meets the top plane z = kTop at s = 0
  const Target b = flat_box();
  EXPECT_NEAR(depth(b, {1.5 * kH, 2.3 * kH, kTop}), 0.0, tol);  // inside a face
  EXPECT_NEAR(depth(b, {2.0 * kH, 1.5 * kH, kTop}), 0.0, tol);  // on the edge between two faces
  EXPECT_NEAR(depth(b, {2.0 * kH, 2.0 * kH, kTop}), 0.0, tol);  // on a node of four faces
  EXPECT_NEAR(depth(b, {0.0, 0.0, kTop}), 0.0, tol);            // on the corner, along two side faces
  // An entry plane below the top: the material above it is a negative depth.
  EXPECT_NEAR(depth(b, {1.5 * kH, 1.5 * kH, kTop - 0.5 * kH}), -0.5 * kH, tol);
}

TEST(PenetrationDepth, DentOfOneColumnIsItsDepthAndARaiseIsNegative) {
  const double dent = 0.3 * kH, tol = 1e-12 * kH;  // reference: the column's top face moved by +-dent, flat
  const Eigen::Vector3d axis(1.5 * kH, 2.5 * kH, kTop);  // centre of column (1, 2)
  for (const double shift : {-dent, dent}) {
    Target b = flat_box();
    for (int i : {1, 2})
      for (int j : {2, 3}) b.nodes.z[node(i, j, kNz)] += shift;
    EXPECT_NEAR(depth(b, axis), -shift, tol) << "top nodes of the column moved by " << shift;
  }
}

TEST(PenetrationDepth, ErodedTopElementIsRemovedAndAnErodedColumnIsCutThrough) {
  const double tol = 1e-12 * kH;  // reference: the hole's floor at kTop - kH; through: kTop (the box's height)
  const Eigen::Vector3d axis(1.5 * kH, 2.5 * kH, kTop);
  Target b = flat_box();
  b.eroded[element(1, 2, kNz - 1)] = 1;
  EXPECT_NEAR(depth(b, axis), kH, tol);
  EXPECT_NEAR(depth(b, {1.2 * kH, 2.9 * kH, kTop}), kH, tol);  // anywhere in the hole's footprint
  for (int k = 0; k < kNz; ++k) b.eroded[element(1, 2, k)] = 1;
  EXPECT_NEAR(through_depth(b.nodes, axis, kDown), kTop, tol);
  EXPECT_NEAR(depth(b, axis), kTop, tol);
  // A line that misses the target altogether is a cut through, too.
  EXPECT_NEAR(depth(flat_box(), {9 * kH, 1.5 * kH, kTop}), kTop, tol);
}

TEST(PenetrationProfile, RowDentIsSeenInsideTheDentedFacesFootprint) {
  // Reference: the top nodes of the row x = 2h moved down by `dent` keep every
  // face planar: depth(o) = dent max(0, 1 - |o| / h) at x = 2h + o.
  const double dent = 0.4 * kH, tol = 1e-12 * kH;
  Target b = flat_box();
  for (int j = 0; j <= kNy; ++j) b.nodes.z[node(2, j, kNz)] -= dent;
  PenetrationProbe probe;
  probe.entry = {2 * kH, 1.7 * kH, kTop};
  probe.direction = kDown;
  probe.across = Eigen::Vector3d::UnitX();
  probe.half_width = 2 * kH;
  probe.points = 17;
  const std::vector<double> profile =
      crater_profile(b.nodes, b.faces(), probe, through_depth(b.nodes, probe.entry, probe.direction));
  ASSERT_EQ(profile.size(), 17u);
  EXPECT_EQ(profile_offset(probe, 0), -2 * kH);
  EXPECT_EQ(profile_offset(probe, 8), 0.0);
  EXPECT_EQ(profile_offset(probe, 16), 2 * kH);
  for (int i = 0; i < probe.points; ++i) {
    const double o = profile_offset(probe, i);
    EXPECT_NEAR(profile[i], dent * std::max(0.0, 1 - std::abs(o) / kH), tol) << "offset " << o;
  }
  // The buffer form gives the same, into a reused vector.
  std::vector<double> again(probe.points, -1.0);
  crater_profile(b.nodes, b.faces(), probe, through_depth(b.nodes, probe.entry, probe.direction), again);
  EXPECT_EQ(again, profile);
}

TEST(PenetrationDepth, TiltedDirectionMeasuresAlongItFromTheEntryPlane) {
  // Reference: the line meets the plane z = kTop at s = (entry.z - kTop) / (-d.z).
  const double tol = 1e-12 * kH;
  const Target b = flat_box();
  const Eigen::Vector3d tilted = Eigen::Vector3d(0.3, -0.2, -1).normalized();
  EXPECT_NEAR(depth(b, {2 * kH, 2 * kH, kTop}, tilted), 0.0, tol);
  EXPECT_NEAR(depth(b, {1.7 * kH, 2.2 * kH, kTop}, tilted), 0.0, tol);
  // An entry 1 mm above the top: +1 mm straight down, 1 mm / |d.z| along the tilt.
  EXPECT_NEAR(depth(b, {2 * kH, 2 * kH, kTop + 1e-3}), 1e-3, tol);
  EXPECT_NEAR(depth(b, {2 * kH, 2 * kH, kTop + 1e-3}, tilted), 1e-3 / -tilted.z(), tol);
}

}  // namespace
}  // namespace awj::fem

namespace awj::fem {
namespace {

// The crater volume over the whole 4 x 4 mm top (probe square of half width
// 2 mm about its centre, kCraterCells^2 cells).
double crater(const Target& b) {
  PenetrationProbe probe;
  probe.entry = {2 * kH, 2 * kH, kTop};
  probe.half_width = 2 * kH;
  probe.points = 41;
  return crater_volume(b.nodes, b.faces(), probe, through_depth(b.nodes, probe.entry, kDown));
}

TEST(CraterVolume, AFlatTopHasNoneAndARaisedOneNone) {
  Target b = flat_box();
  EXPECT_EQ(crater(b), 0.0);
  for (int j = 0; j <= kNy; ++j)
    for (int i = 0; i <= kNx; ++i) b.nodes.z[node(i, j, kNz)] += 0.2 * kH;  // piled up
  EXPECT_EQ(crater(b), 0.0);
}

TEST(CraterVolume, ATopPushedDownUniformlyIsItsAreaTimesTheDrop) {
  // Exact: the depth is the drop on every line; tolerance round-off.
  Target b = flat_box();
  const double drop = 0.1 * kH;
  for (int j = 0; j <= kNy; ++j)
    for (int i = 0; i <= kNx; ++i) b.nodes.z[node(i, j, kNz)] -= drop;
  const double expected = (kNx * kH) * (kNy * kH) * drop;
  EXPECT_NEAR(crater(b), expected, 1e-12 * expected);
}

TEST(CraterVolume, AnErodedPitIsItsVolumeWithinTheHalfCellBandOfItsRim) {
  // Four top elements eroded: a 2 x 2 x 1 mm pit. The midpoint rule counts a
  // cell whole or not at all by its centre, so the error is at most the band
  // of half a cell along the rim: perimeter x cell / 2 x depth.
  Target b = flat_box();
  for (int j = 1; j <= 2; ++j)
    for (int i = 1; i <= 2; ++i) b.eroded[element(i, j, kNz - 1)] = 1;
  const double expected = 2 * kH * 2 * kH * kH;
  const double cell = 4 * kH / kCraterCells;
  EXPECT_NEAR(crater(b), expected, 8 * kH * cell / 2 * kH);
}

}  // namespace
}  // namespace awj::fem

namespace awj::fem {
namespace {

// The mean depth over a footprint of radius `radius` about the top's centre.
double footprint_mean(const Target& b, double radius) {
  PenetrationProbe probe;
  probe.entry = {2 * kH, 2 * kH, kTop};
  probe.footprint_radius = radius;
  return mean_footprint_depth(b.nodes, b.faces(), probe, through_depth(b.nodes, probe.entry, kDown));
}

TEST(MeanFootprintDepth, IsTheDropOfAUniformlyPushedTopAndZeroWithoutAFootprint) {
  // Exact: the depth is the drop on every line; tolerance round-off.
  Target b = flat_box();
  EXPECT_EQ(footprint_mean(b, 1.5 * kH), 0.0);
  const double drop = 0.1 * kH;
  for (int j = 0; j <= kNy; ++j)
    for (int i = 0; i <= kNx; ++i) b.nodes.z[node(i, j, kNz)] -= drop;
  EXPECT_NEAR(footprint_mean(b, 1.5 * kH), drop, 1e-12 * kH);
  EXPECT_EQ(footprint_mean(b, 0.0), 0.0);
}

TEST(MeanFootprintDepth, IsThePitsDepthInsideItAndItsShareOfTheDiscAroundIt) {
  // Four top elements eroded: a 2 x 2 x 1 mm pit centred on the entry.
  Target b = flat_box();
  for (int j = 1; j <= 2; ++j)
    for (int i = 1; i <= 2; ++i) b.eroded[element(i, j, kNz - 1)] = 1;
  // A footprint inside the pit: every line meets its floor 1 mm down.
  EXPECT_NEAR(footprint_mean(b, 0.9 * kH), kH, 1e-12 * kH);
  // A footprint of radius 2 mm holds the whole pit: the mean is the pit's
  // volume over the disc's area, within the half-cell band along the pit's
  // rim and the disc's edge (the midpoint rule counts a cell by its centre).
  const double radius = 2 * kH, cell = 2 * radius / kCraterCells;
  const double disc = M_PI * radius * radius, pit = 2 * kH * 2 * kH * kH;
  const double band = (8 * kH * cell / 2 * kH + pit * 2 * M_PI * radius * cell / 2 / disc) / disc;
  EXPECT_NEAR(footprint_mean(b, radius), pit / disc, band);
}

}  // namespace
}  // namespace awj::fem
