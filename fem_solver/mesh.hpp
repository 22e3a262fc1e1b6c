#pragma once
// Unstructured hexahedral mesh: node coordinates (SoA) and 8-node connectivity
// in the standard local ordering (natural coordinates of corner a given by
// kHexCorner in hex8.hpp).

#include <array>
#include <vector>

namespace awj::fem {

struct Mesh {
  std::vector<double> x, y, z;
  std::vector<std::array<int, 8>> elements;
  int num_nodes() const { return static_cast<int>(x.size()); }
  int num_elements() const { return static_cast<int>(elements.size()); }
};

}  // namespace awj::fem
