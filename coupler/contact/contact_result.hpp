#pragma once
// Output of one contact evaluation; owned and reused by PenaltyContact.

#include <vector>

#include <Eigen/Core>

namespace awj::coupler {

struct ContactResult {
  std::vector<double> particle_fx, particle_fy, particle_fz;  // per particle (N)
  std::vector<double> node_fx, node_fy, node_fz;              // per surface node (N)
  // Per particle: the face of its active pair (-1 when not in contact) and
  // the parametric coordinates of the contact point on that face.
  std::vector<int> particle_face;
  std::vector<double> particle_xi, particle_eta;

  Eigen::Vector3d total_force_on_surface = Eigen::Vector3d::Zero();  // sum of node forces (N)
  double normal_force_sum = 0.0;  // sum over active pairs of the normal force magnitude (N)
  double penalty_energy = 0.0;    // sum over active pairs of 1/2 k g^2 (J)
  int active_pairs = 0;
};

}  // namespace awj::coupler
