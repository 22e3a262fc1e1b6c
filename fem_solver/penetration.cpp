#include "fem_solver/penetration.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace awj::fem {
namespace {

using Vec = Eigen::Vector3d;

// Barycentric slack: a line through an edge or a node of the surface meets
// the faces around it (dimensionless, a fraction of the triangle).
constexpr double kEdgeSlack = 1e-10;
// |det| / (|e1| |e2|) at or below this: the line is parallel to the triangle.
constexpr double kParallel = 1e-12;

// Moller & Trumbore 1997, Sect. 2: o + s d = (1 - u - v) a + u b + v c solved
// by Cramer's rule with p = d x e2, q = (o - a) x e1, det = e1 . p:
// u = (o - a) . p / det, v = d . q / det, s = e2 . q / det.
bool meets_triangle(const Vec& o, const Vec& d, const Vec& a, const Vec& b, const Vec& c, double& s) {
  const Vec e1 = b - a, e2 = c - a;
  const Vec p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) <= kParallel * e1.norm() * e2.norm()) return false;
  const double inv = 1.0 / det;
  const Vec t = o - a;
  const double u = t.dot(p) * inv;
  if (u < -kEdgeSlack || u > 1 + kEdgeSlack) return false;
  const Vec q = t.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < -kEdgeSlack || u + v > 1 + kEdgeSlack) return false;
  s = e2.dot(q) * inv;
  return true;
}

Vec position(const Nodes& n, int a) { return {n.x[a], n.y[a], n.z[a]}; }

}  // namespace

double through_depth(const Nodes& nodes, const Eigen::Vector3d& entry, const Eigen::Vector3d& direction) {
  if (nodes.size() == 0) return 0.0;
  double extent = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < nodes.size(); ++i) {
    extent = std::max(extent, (Vec(nodes.x0[i], nodes.y0[i], nodes.z0[i]) - entry).dot(direction));
  }
  return extent;
}

double depth_along_line(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                        const Eigen::Vector3d& entry, const Eigen::Vector3d& direction, double through_depth) {
  assert(std::abs(direction.norm() - 1) < 1e-9 && "depth_along_line needs a unit direction");
  double first = std::numeric_limits<double>::infinity();
  for (const auto& f : exterior_faces) {
    const Vec corner[4] = {position(nodes, f[0]), position(nodes, f[1]), position(nodes, f[2]),
                           position(nodes, f[3])};
    const Vec centroid = 0.25 * (corner[0] + corner[1] + corner[2] + corner[3]);
    // The four triangles lie in the sphere about the centroid through the
    // farthest corner: a line that passes outside it meets none of them
    // (most faces, checked for the price of five dot products).
    double radius2 = 0;
    for (const Vec& c : corner) radius2 = std::max(radius2, (c - centroid).squaredNorm());
    const Vec to_centroid = centroid - entry;
    const double along = to_centroid.dot(direction);
    if (to_centroid.squaredNorm() - along * along > radius2 * (1 + 1e-6)) continue;
    for (int k = 0; k < 4; ++k) {
      double s = 0;
      if (meets_triangle(entry, direction, corner[k], corner[(k + 1) % 4], centroid, s)) first = std::min(first, s);
    }
  }
  return std::isfinite(first) ? first : through_depth;
}

double profile_offset(const PenetrationProbe& probe, int i) {
  assert(probe.points >= 2);
  // As (2 i - (points - 1)) / (points - 1) half_width: 0 and +-half_width exactly.
  return probe.half_width * (2 * i - (probe.points - 1)) / (probe.points - 1);
}

void crater_profile(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                    const PenetrationProbe& probe, double through_depth, std::vector<double>& depth) {
  depth.resize(static_cast<std::size_t>(probe.points));
  for (int i = 0; i < probe.points; ++i) {
    const Vec entry = probe.entry + profile_offset(probe, i) * probe.across;
    depth[i] = depth_along_line(nodes, exterior_faces, entry, probe.direction, through_depth);
  }
}

std::vector<double> crater_profile(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                                   const PenetrationProbe& probe, double through_depth) {
  std::vector<double> depth;
  crater_profile(nodes, exterior_faces, probe, through_depth, depth);
  return depth;
}

namespace {

// The sum of max(depth, 0) over the centres of the kCraterCells^2 cells of
// the square of half side `half` about the entry, and how many centres were
// taken: all of them, or (`disc`) those within `half` of the entry.
struct PositiveDepthSum {
  double sum = 0.0;
  long cells = 0;
};

PositiveDepthSum positive_depth_sum(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                                    const PenetrationProbe& probe, double through_depth, double half, bool disc) {
  const int cells = kCraterCells;
  const double cell = 2.0 * half / cells;
  const Vec along = probe.direction.cross(probe.across);
  double sum = 0.0;
  long taken = 0;
#pragma omp parallel for reduction(+ : sum, taken) schedule(dynamic, 1)
  for (int i = 0; i < cells; ++i) {
    const double u = -half + (i + 0.5) * cell;
    for (int j = 0; j < cells; ++j) {
      const double v = -half + (j + 0.5) * cell;
      if (disc && u * u + v * v > half * half) continue;
      const Vec entry = probe.entry + u * probe.across + v * along;
      sum += std::max(depth_along_line(nodes, exterior_faces, entry, probe.direction, through_depth), 0.0);
      ++taken;
    }
  }
  return {sum, taken};
}

}  // namespace

double crater_volume(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                     const PenetrationProbe& probe, double through_depth) {
  const double cell = 2.0 * probe.half_width / kCraterCells;
  return positive_depth_sum(nodes, exterior_faces, probe, through_depth, probe.half_width, false).sum * cell * cell;
}

double mean_footprint_depth(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                            const PenetrationProbe& probe, double through_depth) {
  if (!(probe.footprint_radius > 0.0)) return 0.0;
  const PositiveDepthSum d =
      positive_depth_sum(nodes, exterior_faces, probe, through_depth, probe.footprint_radius, true);
  return d.cells > 0 ? d.sum / static_cast<double>(d.cells) : 0.0;
}

}  // namespace awj::fem
