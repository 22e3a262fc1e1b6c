#pragma once
// Shared helpers for the FEM unit tests.

#include <random>

#include "fem_solver/hex8.hpp"

namespace awj::fem::test {

// A strongly distorted but valid hexahedron: an affine map of the
// bi-unit cube plus independent corner perturbations.
inline HexVectors distorted_hex(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.12, 0.12);
  const double affine[3][3] = {{1.3, 0.2, -0.1}, {0.1, 0.9, 0.25}, {-0.2, 0.15, 1.1}};
  HexVectors p;
  for (int a = 0; a < 8; ++a) {
    double xi[3];
    for (int k = 0; k < 3; ++k) xi[k] = 0.5 * kHexCorner[a][k] + jitter(rng);
    p.x[a] = 1e-3 * (affine[0][0] * xi[0] + affine[0][1] * xi[1] + affine[0][2] * xi[2] + 0.4);
    p.y[a] = 1e-3 * (affine[1][0] * xi[0] + affine[1][1] * xi[1] + affine[1][2] * xi[2] - 0.7);
    p.z[a] = 1e-3 * (affine[2][0] * xi[0] + affine[2][1] * xi[1] + affine[2][2] * xi[2] + 0.2);
  }
  return p;
}

}  // namespace awj::fem::test
