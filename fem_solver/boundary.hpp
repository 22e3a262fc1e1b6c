#pragma once
// Kinematic boundary conditions: prescribed nodal velocity components and
// rigid frictionless planar walls.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fem_solver/config.hpp"
#include "fem_solver/nodes.hpp"

namespace awj::fem {

// One velocity component of one node held at a given value.
struct PrescribedDof {
  int node;
  int component;  // 0 = x, 1 = y, 2 = z
  double velocity;
};

// Zero-velocity dofs for the nodes inside each FixedNodes region.
std::vector<PrescribedDof> fixed_dofs(const std::vector<FixedNodes>& fixed, const Nodes& nodes,
                                      double tolerance);

// v_i = value for each prescribed dof.
void apply_prescribed_velocity(const std::vector<PrescribedDof>& dofs, Nodes& nodes);

// Zeroes the given per-node acceleration arrays at each prescribed dof.
void zero_prescribed_acceleration(const std::vector<PrescribedDof>& dofs, double* ax, double* ay,
                                  double* az);

// Throws std::invalid_argument for a zero normal; returns the unit normal.
Eigen::Vector3d unit_wall_normal(const RigidWall& wall, const std::string& field);

// Kinematic wall (LS-DYNA *RIGIDWALL_PLANAR, frictionless): nodes behind the
// plane are moved back onto it and their velocity component into the wall is
// removed. Returns the impulse the wall gave the body (N s).
Eigen::Vector3d enforce_rigid_wall(const Eigen::Vector3d& point, const Eigen::Vector3d& unit_normal,
                                   Nodes& nodes);

}  // namespace awj::fem
