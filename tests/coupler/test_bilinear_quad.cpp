// Shape functions and closest-point projection on the bilinear master segment.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "coupler/contact/bilinear_quad.hpp"

namespace awj::coupler {
namespace {

// A visibly warped, non-rectangular quad: its corners are far from coplanar.
QuadCorners warped_quad() {
  return {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 0.1, 0.15), Eigen::Vector3d(1.1, 1.0, -0.1),
          Eigen::Vector3d(-0.05, 0.9, 0.2)};
}

TEST(BilinearQuad, ShapeFunctionsArePartitionOfUnityAndInterpolateCorners) {
  // Reference: N_a(xi_b, eta_b) = delta_ab and sum_a N_a = 1; tolerance 1e-15.
  const double corner_xi[4] = {-1, 1, 1, -1}, corner_eta[4] = {-1, -1, 1, 1};
  for (int b = 0; b < 4; ++b) {
    const auto n = bilinear_shape_functions(corner_xi[b], corner_eta[b]);
    for (int a = 0; a < 4; ++a) EXPECT_NEAR(n[a], a == b ? 1.0 : 0.0, 1e-15);
  }
  const auto n = bilinear_shape_functions(0.37, -0.81);
  EXPECT_NEAR(n[0] + n[1] + n[2] + n[3], 1.0, 1e-15);
}

TEST(BilinearQuad, NormalFollowsCounterClockwiseCornersOutward) {
  // Reference: for the unit square ordered counter-clockwise seen from +z,
  // (x2-x0) x (x3-x1) points along +z; tolerance 1e-15.
  const QuadCorners square = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0),
                              Eigen::Vector3d(0, 1, 0)};
  EXPECT_NEAR((bilinear_unit_normal(square, 0.2, -0.4) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
}

TEST(BilinearQuad, ClosestPointOnWarpedBilinearQuadIsOrthogonal) {
  // Reference: at an interior minimum of |x(xi,eta) - p|^2 the residual is
  // orthogonal to both tangents. Tolerance: |cos| <= 1e-10.
  const QuadCorners quad = warped_quad();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> in_plane(-0.1, 1.1), height(-0.4, 0.8);
  int interior = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d p(in_plane(rng), in_plane(rng), height(rng));
    const QuadProjection q = project_onto_bilinear_quad(quad, p);
    ASSERT_LE(std::abs(q.xi), 1.0);
    ASSERT_LE(std::abs(q.eta), 1.0);
    if (std::abs(q.xi) > 1.0 - 1e-9 || std::abs(q.eta) > 1.0 - 1e-9) continue;
    ++interior;
    const Eigen::Vector3d residual = p - q.point;
    const QuadTangents t = bilinear_tangents(quad, q.xi, q.eta);
    const double scale = residual.norm();
    if (scale < 1e-12) continue;
    EXPECT_LE(std::abs(residual.dot(t.d_xi)) / (scale * t.d_xi.norm()), 1e-10) << "trial " << trial;
    EXPECT_LE(std::abs(residual.dot(t.d_eta)) / (scale * t.d_eta.norm()), 1e-10) << "trial " << trial;
    EXPECT_TRUE(q.inside);
    EXPECT_NEAR(std::abs(q.signed_distance), scale, 1e-12);
  }
  EXPECT_GT(interior, 1000);
}

TEST(BilinearQuad, ProjectionRecoversParametricCoordinatesAndDistance) {
  // Reference: p = x(xi,eta) + d n(xi,eta) with |d| well inside the focal
  // distance projects back to (xi, eta, d). Tolerance 1e-10.
  const QuadCorners quad = warped_quad();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> parametric(-0.95, 0.95), offset(-0.15, 0.15);
  for (int trial = 0; trial < 2000; ++trial) {
    const double xi = parametric(rng), eta = parametric(rng), d = offset(rng);
    const Eigen::Vector3d p = bilinear_point(quad, xi, eta) + d * bilinear_unit_normal(quad, xi, eta);
    const QuadProjection q = project_onto_bilinear_quad(quad, p);
    EXPECT_NEAR(q.xi, xi, 1e-10) << "trial " << trial;
    EXPECT_NEAR(q.eta, eta, 1e-10) << "trial " << trial;
    EXPECT_NEAR(q.signed_distance, d, 1e-10) << "trial " << trial;
    EXPECT_TRUE(q.inside);
  }
}

TEST(BilinearQuad, PointBeyondAnEdgeIsClampedAndNotInside) {
  // Reference: the closest point of a point beyond the edge xi = 1 of a flat
  // square lies on that edge; exact to 1e-14.
  const QuadCorners square = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0),
                              Eigen::Vector3d(0, 1, 0)};
  const QuadProjection q = project_onto_bilinear_quad(square, Eigen::Vector3d(1.3, 0.25, 0.1));
  EXPECT_NEAR(q.xi, 1.0, 1e-14);
  EXPECT_NEAR(q.eta, -0.5, 1e-14);
  EXPECT_FALSE(q.inside);
  // Exactly over the edge counts as inside (the node is not lost between faces).
  EXPECT_TRUE(project_onto_bilinear_quad(square, Eigen::Vector3d(1.0, 0.25, 0.1)).inside);
}

}  // namespace
}  // namespace awj::coupler
