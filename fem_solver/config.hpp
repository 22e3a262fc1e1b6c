#pragma once
// Input description of one FEM run: material, mesh, boundary conditions and
// numerical controls. Plain data; Solver validates it.

#include <Eigen/Core>
#include <vector>

namespace awj::fem {

// Isotropic linear elastic steel. Defaults: AISI 1018, Wang et al. 2010, Table 3.
struct ElasticMaterial {
  double density = 7860;   // kg/m^3
  double young = 210e9;    // Pa
  double poisson = 0.284;  // -
};

// One axis of a structured box mesh. If `refined`, the cell size grows
// linearly with distance from `focus` so that largest/smallest == size_ratio;
// sizes are normalised so the cells span [min, max] exactly.
struct AxisSpec {
  double min = 0, max = 1;
  int cells = 1;
  bool refined = false;
  double focus = 0;
  double size_ratio = 1;
};

struct BoxMeshSpec {
  AxisSpec x, y, z;
};

// Axis-aligned box, used to select nodes.
struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p, double tol) const {
    return (p.array() >= lo.array() - tol).all() && (p.array() <= hi.array() + tol).all();
  }
};

// Velocity components held at zero for the nodes inside `region`.
struct FixedNodes {
  Box region;
  bool x = false, y = false, z = false;
};

// Rigid frictionless plane. `normal` points toward the body side; nodes may
// not cross to the other side.
struct RigidWall {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

struct Config {
  ElasticMaterial material;
  BoxMeshSpec mesh;
  std::vector<FixedNodes> fixed;
  std::vector<RigidWall> walls;
  Eigen::Vector3d initial_velocity = Eigen::Vector3d::Zero();
  double hourglass_coefficient = 0.1;  // Q_hg of LS-DYNA hourglass type 1
  double time_step_scale = 0.9;        // fraction of the element critical step
};

}  // namespace awj::fem
