#pragma once
// Explicit-dynamics solver: one-point hexahedra with Flanagan-Belytschko
// hourglass control, Jaumann hypoelasticity, lumped mass, central differences
// in velocity-Verlet (kick-drift-kick) form, fixed dofs and rigid walls.
// Choice: the strain rate D and spin W of a step come from v^{n+1/2} on the
// mid-step configuration x^{n+1/2} = x^{n+1} - dt/2 v^{n+1/2} (second order);
// internal and hourglass forces use x^{n+1} (hourglass with v^{n+1/2}).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "fem_solver/boundary.hpp"
#include "fem_solver/config.hpp"
#include "fem_solver/elastic_material.hpp"
#include "fem_solver/element_state.hpp"
#include "fem_solver/mesh.hpp"
#include "fem_solver/nodes.hpp"

namespace awj::fem {

class Solver {
 public:
  // Throws std::invalid_argument naming the offending field.
  explicit Solver(const Config& config);
  // Same, on a given hexahedral mesh instead of config.mesh (positive volumes).
  Solver(const Config& config, const Mesh& mesh);

  double time() const { return time_; }
  long long steps() const { return steps_; }

  // min over elements of time_step_scale * L / c_p with L = V / A_max,
  // evaluated on the configuration at the end of the last step.
  double stable_dt() const { return stable_dt_; }

  // One step of size dt (> 0). Throws std::runtime_error if an element inverts.
  void step(double dt);

  // Steps of stable_dt until exactly t_end (last step shortened), external
  // forces held constant. Returns the number of steps taken.
  int advance_to(double t_end);

  const Nodes& nodes() const { return nodes_; }
  Nodes& nodes_mutable() { return nodes_; }
  void clear_external_forces();

  // Holds all three velocity components of `node` at `velocity` from now on
  // (in addition to the configured fixed regions).
  void prescribe_velocity(int node, const Eigen::Vector3d& velocity);

  int num_elements() const { return static_cast<int>(elements_.size()); }
  const std::vector<std::array<int, 8>>& elements() const { return elements_; }

  const std::vector<std::array<int, 4>>& surface_faces() const { return surface_faces_; }
  int surface_revision() const { return surface_revision_; }
  const std::vector<int>& surface_nodes() const { return surface_nodes_; }

  // Per-element output fields: stress xx, yy, zz, xy, yz, zx, volume and, with
  // material.plastic enabled, back stress and effective plastic strain.
  const ElementState& element_state() const { return state_; }

  Eigen::Vector3d momentum() const;
  double kinetic_energy() const;
  double internal_energy() const { return internal_energy_; }
  double hourglass_energy() const { return hourglass_energy_; }
  // Plastic work sum over steps and elements of V_mid sigma_new : d eps^p (J):
  // the part of internal_energy() dissipated by MAT_PLASTIC_KINEMATIC plus the
  // energy stored in the back stress. Zero while material.plastic is disabled.
  double plastic_work() const { return plastic_work_; }

  // Force the wall exerted on the body during the last step (N).
  Eigen::Vector3d wall_force(int wall) const;
  // Time integral of the wall's normal force since the start (N s).
  double wall_impulse_normal(int wall) const;

 private:
  void compute_element_forces(double dt);  // writes element_force_, state_, stable_dt_
  void gather_internal_acceleration();
  void update_stable_dt();

  Config config_;
  LameConstants lame_;
  double wave_speed_ = 0;

  Nodes nodes_;
  std::vector<std::array<int, 8>> elements_;
  ElementState state_;

  // Race-free assembly: element e writes element_force_[(8 e + a) * 3 + i];
  // node n gathers the slots node_slot_[node_slot_offset_[n] .. [n+1]).
  std::vector<double> element_force_;
  std::vector<int> node_slot_offset_;
  std::vector<int> node_slot_;

  std::vector<double> ax_int_, ay_int_, az_int_;  // internal-force acceleration
  std::vector<PrescribedDof> prescribed_;

  std::vector<Eigen::Vector3d> wall_unit_normal_;
  std::vector<Eigen::Vector3d> wall_force_;
  std::vector<double> wall_impulse_normal_;

  std::vector<std::array<int, 4>> surface_faces_;
  std::vector<int> surface_nodes_;
  int surface_revision_ = 0;

  double time_ = 0;
  long long steps_ = 0;
  double stable_dt_ = 0;
  double internal_energy_ = 0;
  double hourglass_energy_ = 0;
  double plastic_work_ = 0;
};

}  // namespace awj::fem
