#pragma once
// Explicit-dynamics solver: one-point hexahedra with Flanagan-Belytschko
// hourglass control (or, where config.full_integration selects them, fully
// integrated ones, selective_reduced_hex.hpp), Jaumann hypoelasticity, lumped mass, central differences
// in velocity-Verlet (kick-drift-kick) form, fixed dofs and rigid walls.
// Choice: the strain rate D and spin W of a step come from v^{n+1/2} on the
// mid-step configuration x^{n+1/2} = x^{n+1} - dt/2 v^{n+1/2} (second order);
// internal and hourglass forces use x^{n+1} (hourglass with v^{n+1/2}).
// With material.plastic, elements erode at their failure strain, with
// material.johnson_cook at Johnson-Cook damage 1 (erosion.hpp, johnson_cook.hpp);
// config.non_reflecting adds viscous boundaries (boundary.hpp); the energy
// account is energy_balance() (energy_balance.hpp).

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "fem_solver/boundary.hpp"
#include "fem_solver/config.hpp"
#include "fem_solver/elastic_material.hpp"
#include "fem_solver/element_loop.hpp"
#include "fem_solver/element_state.hpp"
#include "fem_solver/energy_balance.hpp"
#include "fem_solver/mesh.hpp"
#include "fem_solver/nodes.hpp"
#include "fem_solver/selective_reduced_hex.hpp"
#include "fem_solver/time_levels.hpp"

namespace awj::fem {

class Solver {
 public:
  // Throws std::invalid_argument naming the offending field.
  explicit Solver(const Config& config);
  // Same, on a given hexahedral mesh instead of config.mesh (positive volumes).
  Solver(const Config& config, const Mesh& mesh);

  double time() const { return time_; }
  long long steps() const { return steps_; }

  // min over live elements of time_step_scale * L / c_p with L = V / A_max,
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
  // (in addition to the configured fixed regions); a later call for the same
  // node replaces the value (no allocation then). No effect on a detached node.
  void prescribe_velocity(int node, const Eigen::Vector3d& velocity);

  int num_elements() const { return static_cast<int>(elements_.size()); }
  const std::vector<std::array<int, 8>>& elements() const { return elements_; }

  // Mixed time integration (config.max_time_level, time_levels.hpp): each
  // element's level (updated every 2^level steps; all 0 when single rate),
  // and the element updates taken so far (one per element and update).
  const std::vector<unsigned char>& element_time_levels() const { return element_level_; }
  long long element_updates() const { return element_updates_; }

  // Exterior faces of the live elements; recomputed after each erosion, when
  // surface_revision() increments.
  const std::vector<std::array<int, 4>>& surface_faces() const { return surface_faces_; }
  int surface_revision() const { return surface_revision_; }
  const std::vector<int>& surface_nodes() const { return surface_nodes_; }

  // Per-element output fields: stress xx, yy, zz, xy, yz, zx, volume and, with
  // material.plastic enabled, back stress and effective plastic strain, with
  // material.johnson_cook plastic strain, temperature and damage; the
  // erosion flag and each element's energies.
  const ElementState& element_state() const { return state_; }

  // The elements integrated at 2 x 2 x 2 points (config.full_integration,
  // selective_reduced_hex.hpp), ascending; the others are one-point bricks.
  const std::vector<int>& fully_integrated_elements() const { return full_elements_; }

  // Of the live (not detached) nodes.
  Eigen::Vector3d momentum() const;
  double kinetic_energy() const;
  // Of the live elements.
  double internal_energy() const { return internal_energy_; }
  double hourglass_energy() const { return hourglass_energy_; }
  // Plastic work sum over steps and elements of V_mid sigma_new : d eps^p (J):
  // the part of the internal energy dissipated by MAT_PLASTIC_KINEMATIC plus
  // the energy stored in the back stress, or dissipated by Johnson-Cook
  // plasticity, of all elements, eroded ones included. Zero while neither
  // material.plastic nor material.johnson_cook is enabled.
  double plastic_work() const { return plastic_work_; }

  // Erosion (erosion.hpp): counts and what the eroded elements and detached
  // nodes took with them at the moment they left.
  int eroded_elements() const { return eroded_elements_; }
  int detached_nodes() const { return detached_nodes_; }
  bool node_detached(int node) const { return node_live_[node] == 0; }
  double eroded_mass() const { return eroded_mass_; }
  Eigen::Vector3d eroded_momentum() const { return eroded_momentum_; }
  double eroded_kinetic_energy() const { return eroded_kinetic_; }
  double eroded_internal_energy() const { return eroded_internal_; }
  double eroded_hourglass_energy() const { return eroded_hourglass_; }
  // Energy taken out by the non-reflecting boundaries (J, >= 0).
  double boundary_absorbed_energy() const { return boundary_absorbed_; }
  // Work done on the body by the external forces, the prescribed velocities
  // and the rigid walls (J), paired with v^{n+1/2} (energy_balance.hpp).
  double external_work() const { return external_work_; }
  /// The part of external_work() done by the external (coupling) forces alone.
  double coupling_work() const { return coupling_work_; }
  // Faces of config.non_reflecting that still carry a dashpot (owner live).
  const std::vector<std::array<int, 4>>& non_reflecting_faces() const { return dashpot_faces_; }
  EnergyBalance energy_balance() const;

  // Checkpoint and restart: lists every value a later step reads, for a
  // Visitor that saves it or one that restores it into a Solver freshly
  // built from the same Config (state_visit.hpp); defined in
  // solver_state.hpp, which the code that checkpoints includes.
  template <class Visitor>
  void visit_state(Visitor& v);

  // Force the wall exerted on the body during the last step (N).
  Eigen::Vector3d wall_force(int wall) const;
  // Time integral of the wall's normal force since the start (N s).
  double wall_impulse_normal(int wall) const;

 private:
  // Writes element_force_, state_, stable_dt_; returns the number of
  // elements that met a failure criterion in this step (flag 2 in state_.eroded).
  int compute_element_forces(double dt);
  // Fills full_elements_, one_point_skip_ and points_ from config.full_integration.
  void select_full_integration(const Config& config);
  // Throws the inverted-element error for the lowest inverted element.
  [[noreturn]] void throw_inverted(const ElementLoopTotals& totals) const;
  // First half kick, prescribed-velocity reset and drift; returns the
  // constraint work. Then, after the element loop, the force gather and the
  // second half kick; returns the external power f_ext . v^{n+1/2}.
  double kick_and_drift(double dt);
  template <bool Levels>
  double gather_and_kick(double half_dt);
  // The mixed time integration (solver_time_levels.cpp): levels and their
  // element lists from the critical steps, the intervals that start at this
  // step (their start time, half step and start positions), the updates of
  // the levels whose interval ends at it, and the accelerations regrouped
  // by the new levels at the end of a cycle of 2^max_level steps.
  void assign_levels();
  void begin_level_intervals(double dt);
  ElementLoopTotals update_ending_levels(const ElementLoopInput& in, double dt);
  void end_level_cycle();
  double work_in_progress() const;  // of the coarse levels' held forces (solver_accounts.cpp)
  // Whether a level's interval starts at the step about to be taken (after
  // a step: whether it is synchronised, not in progress), and whether it
  // ends at the step being taken.
  bool level_starts(int level) const { return (cycle_step_ & ((1 << level) - 1)) == 0; }
  bool level_ends(int level) const { return ((cycle_step_ + 1) & ((1 << level) - 1)) == 0; }
  void update_stable_dt();
  void process_erosion();  // the rare step with new eroded elements: allocates
  void detach_node(int node);
  void set_prescribed(int node, int component, double velocity);
  void index_dashpots();                // slots of dashpot_faces_, keeping the forces of kept nodes
  void dashpot_kick(double half_dt);    // after the explicit second half kick

  Config config_;
  LameConstants lame_;
  double wave_speed_ = 0;

  Nodes nodes_;
  std::vector<std::array<int, 8>> elements_;
  ElementState state_;
  std::vector<int> full_elements_;           // fully integrated elements
  std::vector<unsigned char> one_point_skip_;  // 1 for those: the lane loop leaves them alone
  GaussPointState points_;                    // their Gauss points' history

  // Race-free assembly: element e writes element_force_[(8 e + a) * 3 + i];
  // node n gathers the slots node_slot_[node_slot_offset_[n] .. [n+1]).
  std::vector<double> element_force_;
  std::vector<int> node_slot_offset_;
  std::vector<int> node_slot_;

  std::vector<double> ax_int_, ay_int_, az_int_;  // internal-force acceleration
  std::vector<PrescribedDof> prescribed_;         // unique (node, component)
  std::vector<int> dof_index_;                    // 3 node + component -> prescribed_ entry or -1
  std::vector<unsigned char> node_live_;          // 0 once detached

  // Non-reflecting faces and their nodes ("slots"): per slot the damping
  // matrix C (6), the dashpot force f = -C v^{n+1} of the last step end (3,
  // acting in both half kicks like any force) and v^{n+1/2} (3).
  std::vector<std::array<int, 4>> dashpot_faces_;
  std::vector<int> dashpot_owner_;                  // element of each face
  std::vector<std::array<int, 4>> dashpot_face_slot_;
  std::vector<int> dashpot_nodes_;                  // node of each slot
  std::vector<double> dashpot_damping_, dashpot_force_, dashpot_mid_velocity_;
  double rho_cp_ = 0, rho_cs_ = 0;                 // impedances rho c_p, rho c_s (Pa s/m)

  std::vector<Eigen::Vector3d> wall_unit_normal_;
  std::vector<Eigen::Vector3d> wall_force_;
  std::vector<double> wall_impulse_normal_;

  std::vector<std::array<int, 4>> surface_faces_;
  std::vector<int> surface_nodes_;
  int surface_revision_ = 0;

  // Mixed time integration; empty while max_level_ is 0. Per level k >= 1,
  // SoA blocks of 3 N (x, y, z): level_acc_ the acceleration the level-k
  // elements gave at their last update, level_start_x_ the positions at the
  // start of the level's interval; mean_velocity_ (3 N) the mean velocity
  // over an ending interval, as the elements of that level see it.
  int max_level_ = 0;
  std::vector<unsigned char> element_level_;
  std::vector<unsigned char> loaded_element_;  // 1: has carried an external force, stays at level 0
  std::vector<int> level_one_point_[kMaxTimeLevel + 1];
  std::vector<int> level_full_[kMaxTimeLevel + 1], level_full_block_[kMaxTimeLevel + 1];
  std::vector<int> full_block_;  // element -> its block of points_, -1 if one-point
  std::vector<double> level_acc_, level_start_x_, mean_velocity_;
  std::vector<unsigned char> node_loaded_;
  double level_start_time_[kMaxTimeLevel + 1] = {};
  double level_half_[kMaxTimeLevel + 1] = {};  // of the kick at an interval's start, then of the one at its end
  int starting_levels_[kMaxTimeLevel] = {}, starting_count_ = 0;  // levels >= 1 starting at this step
  int cycle_step_ = 0;
  double last_fine_step_ = std::numeric_limits<double>::infinity();  // none yet
  long long element_updates_ = 0;

  double time_ = 0;
  long long steps_ = 0;
  double stable_dt_ = 0;
  double internal_energy_ = 0;
  double hourglass_energy_ = 0;
  double plastic_work_ = 0;

  int eroded_elements_ = 0, detached_nodes_ = 0;
  double eroded_mass_ = 0, eroded_kinetic_ = 0, eroded_internal_ = 0, eroded_hourglass_ = 0;
  Eigen::Vector3d eroded_momentum_ = Eigen::Vector3d::Zero();
  double boundary_absorbed_ = 0, external_work_ = 0, coupling_work_ = 0;
  double kinetic0_ = 0, internal0_ = 0;  // taken at the start of the first step
};

}  // namespace awj::fem
