#include "fem_solver/box_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace awj::fem {
namespace {

[[noreturn]] void reject(const std::string& field, const std::string& what, double value) {
  throw std::invalid_argument(field + " " + what + " (got " + std::to_string(value) + ")");
}

void validate(const AxisSpec& axis, const std::string& field) {
  if (axis.cells < 1) reject(field + ".cells", "must be >= 1", axis.cells);
  if (!(std::isfinite(axis.min) && std::isfinite(axis.max)))
    reject(field + ".min/max", "must be finite", axis.max);
  if (!(axis.max > axis.min)) reject(field + ".max", "must exceed " + field + ".min", axis.max);
  if (!axis.refined) return;
  if (!(axis.size_ratio >= 1) || !std::isfinite(axis.size_ratio))
    reject(field + ".size_ratio", "must be >= 1", axis.size_ratio);
  if (!(axis.focus >= axis.min && axis.focus <= axis.max))
    reject(field + ".focus", "must lie within [min, max]", axis.focus);
}

// Sizes 1 + (r - 1) (d_i - d_min) / (d_max - d_min) of the cells whose
// centres lie at d_i from the focus; ratio max/min is exactly r unless all
// cells are equidistant (then uniform).
std::vector<double> graded_sizes(const std::vector<double>& distance, double ratio) {
  const auto [lo, hi] = std::minmax_element(distance.begin(), distance.end());
  const double d_min = *lo, d_span = *hi - *lo;
  std::vector<double> size(distance.size(), 1.0);
  if (d_span <= 0) return size;
  for (std::size_t i = 0; i < size.size(); ++i)
    size[i] = 1.0 + (ratio - 1.0) * (distance[i] - d_min) / d_span;
  return size;
}

}  // namespace

std::vector<double> axis_coordinates(const AxisSpec& axis, const std::string& field) {
  validate(axis, field);
  const int n = axis.cells;
  const double span = axis.max - axis.min;
  std::vector<double> size(static_cast<std::size_t>(n), span / n);
  if (axis.refined && axis.size_ratio > 1 && n > 1) {
    // Fixed point: size linear in the distance of the cell centre from the
    // focus, distances taken on the mesh the sizes produce.
    std::vector<double> distance(size.size());
    for (int iteration = 0; iteration < 200; ++iteration) {
      double left = axis.min;
      for (int i = 0; i < n; ++i) {
        distance[i] = std::abs(left + 0.5 * size[i] - axis.focus);
        left += size[i];
      }
      std::vector<double> next = graded_sizes(distance, axis.size_ratio);
      double total = 0;
      for (double s : next) total += s;
      double change = 0;
      for (int i = 0; i < n; ++i) {
        next[i] *= span / total;
        change = std::max(change, std::abs(next[i] - size[i]));
      }
      size.swap(next);
      if (change < 1e-14 * span) break;
    }
  }
  std::vector<double> coordinate(static_cast<std::size_t>(n) + 1);
  coordinate[0] = axis.min;
  for (int i = 0; i < n; ++i) coordinate[i + 1] = coordinate[i] + size[i];
  coordinate[n] = axis.max;  // exact bound despite summation round-off
  return coordinate;
}

Mesh build_box_mesh(const BoxMeshSpec& spec) {
  const std::vector<double> cx = axis_coordinates(spec.x, "mesh.x");
  const std::vector<double> cy = axis_coordinates(spec.y, "mesh.y");
  const std::vector<double> cz = axis_coordinates(spec.z, "mesh.z");
  const int nx = spec.x.cells + 1, ny = spec.y.cells + 1, nz = spec.z.cells + 1;
  Mesh mesh;
  const std::size_t num_nodes = static_cast<std::size_t>(nx) * ny * nz;
  mesh.x.reserve(num_nodes);
  mesh.y.reserve(num_nodes);
  mesh.z.reserve(num_nodes);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        mesh.x.push_back(cx[i]);
        mesh.y.push_back(cy[j]);
        mesh.z.push_back(cz[k]);
      }
  auto node = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  mesh.elements.reserve(static_cast<std::size_t>(spec.x.cells) * spec.y.cells * spec.z.cells);
  for (int k = 0; k < spec.z.cells; ++k)
    for (int j = 0; j < spec.y.cells; ++j)
      for (int i = 0; i < spec.x.cells; ++i)
        mesh.elements.push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                                 node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1),
                                 node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)});
  return mesh;
}

}  // namespace awj::fem
