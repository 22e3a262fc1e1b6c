#pragma once
// Structured (tensor-grid) hexahedral mesh of an axis-aligned box.

#include <string>
#include <vector>

#include "fem_solver/config.hpp"
#include "fem_solver/mesh.hpp"

namespace awj::fem {

// Node coordinates along one axis (cells + 1 values, first == min and
// last == max exactly). Throws std::invalid_argument naming `field`.
std::vector<double> axis_coordinates(const AxisSpec& axis, const std::string& field);

// Nodes numbered x fastest, then y, then z; hexes likewise.
Mesh build_box_mesh(const BoxMeshSpec& spec);

}  // namespace awj::fem
