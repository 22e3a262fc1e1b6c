// The nearest-face search (coupler/contact/nearest_face.hpp) visits faces
// nearest bounding box first and stops where no further face can change its
// choice. Reference: the same choice with every face of the cell projected
// (select_face_exhaustive). Tolerance: none, the two must agree bit for bit,
// on warped surfaces and on a pitted one (creases, rims, points inside the
// solid and behind several faces), for a contact radius and a support reach.
#include <gtest/gtest.h>

#include <random>

#include "contact_test_meshes.hpp"
#include "coupler/contact/face_hash.hpp"
#include "coupler/contact/nearest_face.hpp"

namespace awj::coupler {
namespace {

void expect_same(const SelectedFace& a, const SelectedFace& b, const Eigen::Vector3d& p) {
  SCOPED_TRACE(::testing::Message() << "p = (" << p.x() << ", " << p.y() << ", " << p.z() << ")");
  EXPECT_EQ(a.face, b.face);
  EXPECT_EQ(a.nearest_face, b.nearest_face);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.inside_depth, b.inside_depth);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.projection.xi, b.projection.xi);
  EXPECT_EQ(a.projection.eta, b.projection.eta);
  EXPECT_EQ(a.projection.inside, b.projection.inside);
}

// Random points within `band` of the surface's plane over its footprint.
int compare_over(const SurfaceInterface& surface, double extent, double band, double radius, std::mt19937& rng) {
  FaceHash hash;
  hash.build(surface, radius);
  std::uniform_real_distribution<double> across(0.0, extent), height(-band, band);
  int inside = 0;
  for (int k = 0; k < 4000; ++k) {
    const Eigen::Vector3d p(across(rng), across(rng), height(rng));
    const SelectedFace bounded = select_face(hash, surface, p, radius);
    const SelectedFace exhaustive = select_face_exhaustive(hash, surface, p, radius);
    expect_same(bounded, exhaustive, p);
    inside += exhaustive.inside_depth > 0.0;
  }
  return inside;
}

TEST(NearestFace, TheBoundedSearchChoosesWhatProjectingEveryFaceChooses) {
  std::mt19937 rng(7);
  constexpr int kCells = 24;
  constexpr double kSpacing = 0.07e-3;  // the coarse AWJM case's smallest face
  constexpr double kExtent = kCells * kSpacing;
  // A gently warped surface, and one with pits: every fifth node sunk by up
  // to two faces, so that faces meet at creases and rims and points lie
  // behind several faces.
  const SurfaceInterface warped = testing::make_grid_surface(kCells, kCells, kSpacing, 0.05 * kSpacing, 1e-6, 0, rng);
  SurfaceInterface pitted = testing::make_grid_surface(kCells, kCells, kSpacing, 0.05 * kSpacing, 1e-6, 0, rng);
  std::uniform_real_distribution<double> sink(0.0, 2.0 * kSpacing);
  for (std::size_t n = 0; n < pitted.z.size(); n += 5) pitted.z[n] -= sink(rng);
  for (const double radius : {0.045e-3, 0.4e-3}) {  // a grain's contact radius; the support reach at h = 0.2 mm
    SCOPED_TRACE(::testing::Message() << "radius " << radius);
    compare_over(warped, kExtent, 2 * radius, radius, rng);
    const int inside = compare_over(pitted, kExtent, 2 * radius, radius, rng);
    EXPECT_GT(inside, 100);  // the inside path was exercised
  }
}

}  // namespace
}  // namespace awj::coupler
