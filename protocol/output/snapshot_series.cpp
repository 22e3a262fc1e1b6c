#include "protocol/output/snapshot_series.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "protocol/output/atomic_file.hpp"
#include "protocol/output/h5_file.hpp"

namespace awj::protocol::output {

static_assert(sizeof(int) == sizeof(std::int32_t), "connectivity is stored as int32");

SnapshotSeries::SnapshotSeries(std::string directory, std::string prefix, Topology topology)
    : directory_(std::move(directory)),
      prefix_(std::move(prefix)),
      topology_(topology),
      xdmf_(prefix_, topology) {
  if (prefix_.empty() || prefix_.find('/') != std::string::npos) {
    throw std::invalid_argument("snapshot prefix must be a non-empty file name stem: '" + prefix_ + "'");
  }
  // An empty directory means the working directory, which needs no creating.
  if (!directory_.empty()) std::filesystem::create_directories(directory_);
  xdmf_path_ = (std::filesystem::path(directory_) / (prefix_ + ".xdmf")).string();
}

std::string SnapshotSeries::snapshot_name(std::size_t index) const {
  char number[32];
  std::snprintf(number, sizeof number, "_%06zu.h5", index);
  return prefix_ + number;
}

std::string SnapshotSeries::snapshot_path(std::size_t index) const {
  return (std::filesystem::path(directory_) / snapshot_name(index)).string();
}

void SnapshotSeries::validate(double time, const double* x, const double* y, const double* z,
                              std::size_t n_points, const int* hex_connectivity,
                              std::size_t n_cells, const std::vector<Field>& fields) const {
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("snapshot '" + prefix_ + "': " + why);
  };
  if (!std::isfinite(time)) bad("time is not finite");
  if (n_points > 0 && (x == nullptr || y == nullptr || z == nullptr)) bad("null coordinates");
  if (n_points > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    bad("too many points for int32 connectivity");
  }
  const bool hexahedra = topology_ == Topology::Hexahedra;
  const std::size_t cells = hexahedra ? n_cells : n_points;
  if (hexahedra && n_cells > 0) {
    if (hex_connectivity == nullptr) bad("null connectivity");
    // An out-of-range index would crash the viewer rather than this process.
    for (std::size_t i = 0; i < 8 * n_cells; ++i) {
      if (hex_connectivity[i] < 0 || static_cast<std::size_t>(hex_connectivity[i]) >= n_points) {
        bad("connectivity index out of range");
      }
    }
  }
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Field& f = fields[i];
    if (f.name.empty() || f.name.find('/') != std::string::npos || f.name == "coordinates" ||
        f.name == "connectivity") {
      bad("invalid field name '" + f.name + "'");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (fields[j].name == f.name) bad("duplicate field '" + f.name + "'");
    }
    if (xdmf_attribute_type(f.components) == nullptr) {
      bad("field '" + f.name + "' must have 1, 3, 6 or 9 components");
    }
    const std::size_t expected = f.center == Field::Cell ? cells : n_points;
    if (f.count != expected) bad("field '" + f.name + "' has the wrong count");
    if (f.count > 0 && f.data == nullptr) bad("field '" + f.name + "' has null data");
  }
}

void SnapshotSeries::write(double time, const double* x, const double* y, const double* z,
                           std::size_t n_points, const int* hex_connectivity, std::size_t n_cells,
                           const std::vector<Field>& fields) {
  validate(time, x, y, z, n_points, hex_connectivity, n_cells, fields);
  const bool hexahedra = topology_ == Topology::Hexahedra;
  if (!hexahedra) n_cells = n_points;

  xyz_.resize(3 * n_points);
  for (std::size_t i = 0; i < n_points; ++i) {
    xyz_[3 * i] = x[i];
    xyz_[3 * i + 1] = y[i];
    xyz_[3 * i + 2] = z[i];
  }
  if (!hexahedra && point_cells_.size() < n_points) {
    // Identity cell list for Polyvertex; only the new tail needs filling.
    const std::size_t old = point_cells_.size();
    point_cells_.resize(n_points);
    std::iota(point_cells_.begin() + static_cast<std::ptrdiff_t>(old), point_cells_.end(),
              static_cast<std::int32_t>(old));
  }

  const std::size_t index = count();
  const std::string name = snapshot_name(index);
  const std::string path = snapshot_path(index);
  atomic_write(path, [&](const std::string& tmp) {
    H5File file(tmp);
    file.write("coordinates", xyz_.data(), n_points, 3);
    if (hexahedra) {
      file.write("connectivity", hex_connectivity, n_cells, 8);
    } else {
      file.write("connectivity", point_cells_.data(), n_points, 1);
    }
    for (const Field& f : fields) {
      file.write(f.name, f.data, f.count, static_cast<std::size_t>(f.components));
    }
    file.write_attribute("time", time);
    file.close();
  });

  // The index only ever names snapshot files that are already complete.
  xdmf_.add_grid(time, name, n_points, n_cells, fields);
  xdmf_.write(xdmf_path_);
}

}  // namespace awj::protocol::output
