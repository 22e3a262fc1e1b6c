#pragma once
// Shared helpers for the FEM unit tests.

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <vector>

#include "fem_solver/box_mesher.hpp"
#include "fem_solver/config.hpp"
#include "fem_solver/hex8.hpp"
#include "fem_solver/solver.hpp"

namespace awj::fem::test {

// What building a Solver from `config` says: the std::invalid_argument
// message, or "accepted".
inline std::string rejection(const Config& config) {
  try {
    Solver solver(config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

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

// The patch of tests/fem/patch_test.cpp: 3 x 3 x 3 bricks of 1 mm whose
// interior nodes are moved by up to 0.3 mm (seed 7); boundary[n] marks the
// nodes on the outside. Sets config.mesh.
struct DistortedPatch {
  Mesh mesh;
  std::vector<bool> boundary;
};
inline DistortedPatch distorted_patch(Config& config) {
  const double h = 1e-3;
  config.mesh.x = {0.0, 3 * h, 3};
  config.mesh.y = {0.0, 3 * h, 3};
  config.mesh.z = {0.0, 3 * h, 3};
  DistortedPatch patch{build_box_mesh(config.mesh), {}};
  Mesh& mesh = patch.mesh;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3 * h, 0.3 * h);
  patch.boundary.resize(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const int i = n % 4, j = (n / 4) % 4, k = n / 16;
    patch.boundary[n] = i == 0 || i == 3 || j == 0 || j == 3 || k == 0 || k == 3;
    if (patch.boundary[n]) continue;
    mesh.x[n] += jitter(rng);
    mesh.y[n] += jitter(rng);
    mesh.z[n] += jitter(rng);
  }
  return patch;
}

// Drives v = G x0 (symmetric G, 1/s) on the boundary nodes, every node
// starting with it, for `steps` stable steps; returns the Hooke stress of the
// discrete logarithmic strain sum_n dt_n G (I + t_{n+1/2} G)^-1, which is
// what the mid-step velocity gradient of v = G x0 integrates to (no spin),
// for the default ElasticMaterial.
inline Eigen::Matrix3d drive_linear_field(Solver& solver, const std::vector<bool>& boundary, const Eigen::Matrix3d& G,
                                          int steps) {
  Nodes& nodes = solver.nodes_mutable();
  for (int n = 0; n < nodes.size(); ++n) {
    const Eigen::Vector3d v = G * Eigen::Vector3d(nodes.x0[n], nodes.y0[n], nodes.z0[n]);
    nodes.vx[n] = v.x(), nodes.vy[n] = v.y(), nodes.vz[n] = v.z();
    if (boundary[n]) solver.prescribe_velocity(n, v);
  }
  Eigen::Matrix3d strain = Eigen::Matrix3d::Zero();
  for (int s = 0; s < steps; ++s) {
    const double dt = solver.stable_dt();
    strain += dt * G * (Eigen::Matrix3d::Identity() + (solver.time() + 0.5 * dt) * G).inverse();
    solver.step(dt);
  }
  const ElasticMaterial m;
  const double lambda = m.young * m.poisson / ((1 + m.poisson) * (1 - 2 * m.poisson));
  const double mu = m.young / (2 * (1 + m.poisson));
  return lambda * strain.trace() * Eigen::Matrix3d::Identity() + 2 * mu * strain;
}

// Every element's stress is `stress`, to 1e-9 of its largest component
// (round-off after the drive above).
inline void expect_uniform_stress(const Solver& solver, const Eigen::Matrix3d& stress) {
  const double scale = stress.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 1e6);
  const ElementState& e = solver.element_state();
  for (int k = 0; k < solver.num_elements(); ++k) {
    EXPECT_NEAR(e.sxx[k], stress(0, 0), 1e-9 * scale) << k;
    EXPECT_NEAR(e.syy[k], stress(1, 1), 1e-9 * scale) << k;
    EXPECT_NEAR(e.szz[k], stress(2, 2), 1e-9 * scale) << k;
    EXPECT_NEAR(e.sxy[k], stress(0, 1), 1e-9 * scale) << k;
    EXPECT_NEAR(e.syz[k], stress(1, 2), 1e-9 * scale) << k;
    EXPECT_NEAR(e.szx[k], stress(2, 0), 1e-9 * scale) << k;
  }
}

// An elastic bar of 100 x 2 x 2 bricks (20 x 1 x 1 mm) in 1-D strain
// (lateral motion held) moving at `speed` (default 10 m/s) onto a rigid wall
// at x = 0.
struct BarOnWall {
  double length = 20e-3, width = 1e-3, speed = 10.0;
  Config config;
};
inline BarOnWall bar_on_rigid_wall(double speed = 10.0) {
  BarOnWall bar;
  bar.speed = speed;
  Config& config = bar.config;
  config.mesh.x = {0.0, bar.length, 100};
  config.mesh.y = {0.0, bar.width, 2};
  config.mesh.z = {0.0, bar.width, 2};
  FixedNodes lateral;
  lateral.region.lo = Eigen::Vector3d(-1.0, -1.0, -1.0);
  lateral.region.hi = Eigen::Vector3d(1.0, 1.0, 1.0);
  lateral.y = lateral.z = true;
  config.fixed.push_back(lateral);
  config.walls.push_back(RigidWall{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()});
  config.initial_velocity = Eigen::Vector3d(-bar.speed, 0.0, 0.0);
  return bar;
}

}  // namespace awj::fem::test
