#pragma once
// Solver::visit_state, the Solver's evolving state for checkpoint and
// restart. A header of its own because the template reads the Solver's
// private members and is instantiated only by its users' Visitor types (the
// adapter's HDF5 checkpoint, the tests): the physics library itself stays free
// of any file format.
//
// Saved: every value a later step reads, bit for bit. Not saved, because the
// constructor rebuilds them identically from the same Config: the mesh
// (connectivity, initial positions, lumped masses, initial volumes), the
// node -> element slots, material constants and impedances, the wall normals,
// the fully integrated elements and their blocks. dof_index_ is rebuilt from
// the restored prescribed dofs, as the erosion rebuilds it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "fem_solver/solver.hpp"
#include "fem_solver/state_visit.hpp"

namespace awj::fem {

template <class Visitor>
void Solver::visit_state(Visitor& v) {
  namespace sv = state_visit;
  // A checkpoint of another mesh is refused before anything is applied.
  std::int64_t node_count = nodes_.size(), element_count = num_elements(), levels = max_level_;
  v.scalar("node_count", node_count);
  v.scalar("element_count", element_count);
  v.scalar("max_time_level", levels);
  if (node_count != nodes_.size() || element_count != num_elements() || levels != max_level_)
    throw std::runtime_error("fem checkpoint: " + std::to_string(node_count) + " nodes, " +
                             std::to_string(element_count) + " elements and max time level " +
                             std::to_string(levels) + " where the configured model has " +
                             std::to_string(nodes_.size()) + ", " + std::to_string(num_elements()) + " and " +
                             std::to_string(max_level_) + " (a checkpoint of another case?)");

  auto node_keys = v.nested("nodes");
  nodes_.visit_state(node_keys);
  auto element_keys = v.nested("elements");
  state_.visit_state(element_keys);
  auto point_keys = v.nested("gauss_points");
  points_.visit_state(point_keys);
  // The element forces of the last update: a coarse level's, and an eroded
  // element's zero, are read again at later steps.
  sv::same_size(v, "element_force", element_force_);
  sv::same_size(v, "ax_int", ax_int_);
  sv::same_size(v, "ay_int", ay_int_);
  sv::same_size(v, "az_int", az_int_);
  sv::same_size(v, "node_live", node_live_);

  // Prescribed dofs: erosion drops those of detached nodes, prescribe_velocity adds some.
  std::vector<int> dof_node, dof_component;
  std::vector<double> dof_velocity;
  if constexpr (Visitor::saving)
    for (const PrescribedDof& d : prescribed_) {
      dof_node.push_back(d.node);
      dof_component.push_back(d.component);
      dof_velocity.push_back(d.velocity);
    }
  v.array("prescribed.node", dof_node);
  v.array("prescribed.component", dof_component);
  v.array("prescribed.velocity", dof_velocity);
  if constexpr (!Visitor::saving) {
    if (dof_component.size() != dof_node.size() || dof_velocity.size() != dof_node.size())
      throw std::runtime_error("fem checkpoint: the prescribed dofs' arrays differ in length");
    prescribed_.clear();
    std::fill(dof_index_.begin(), dof_index_.end(), -1);
    for (std::size_t i = 0; i < dof_node.size(); ++i) set_prescribed(dof_node[i], dof_component[i], dof_velocity[i]);
  }

  // Dashpots: the faces still carrying one, their slots and the force of the last step end.
  sv::packed(v, "dashpot.faces", dashpot_faces_);
  v.array("dashpot.owner", dashpot_owner_);
  sv::packed(v, "dashpot.face_slot", dashpot_face_slot_);
  v.array("dashpot.nodes", dashpot_nodes_);
  v.array("dashpot.damping", dashpot_damping_);
  v.array("dashpot.force", dashpot_force_);
  v.array("dashpot.mid_velocity", dashpot_mid_velocity_);

  sv::vectors3(v, "wall.force", wall_force_);
  sv::same_size(v, "wall.impulse_normal", wall_impulse_normal_);

  sv::packed(v, "surface.faces", surface_faces_);
  v.array("surface.nodes", surface_nodes_);
  v.scalar("surface.revision", surface_revision_);

  // Mixed time integration (all empty or zero while single rate).
  auto t = v.nested("time_levels");
  sv::same_size(t, "element_level", element_level_);
  sv::same_size(t, "loaded_element", loaded_element_);
  for (int k = 0; k <= kMaxTimeLevel; ++k) {
    const std::string level = std::to_string(k);
    t.array("one_point." + level, level_one_point_[k]);
    t.array("full." + level, level_full_[k]);
    t.array("full_block." + level, level_full_block_[k]);
  }
  sv::same_size(t, "acceleration", level_acc_);
  sv::same_size(t, "start_position", level_start_x_);
  sv::same_size(t, "mean_velocity", mean_velocity_);
  sv::same_size(t, "node_loaded", node_loaded_);
  sv::fixed(t, "start_time", level_start_time_);
  sv::fixed(t, "half", level_half_);
  sv::fixed(t, "starting_levels", starting_levels_);
  t.scalar("starting_count", starting_count_);
  t.scalar("cycle_step", cycle_step_);
  t.scalar("last_fine_step", last_fine_step_);
  t.scalar("element_updates", element_updates_);

  v.scalar("time", time_);
  v.scalar("steps", steps_);
  v.scalar("stable_dt", stable_dt_);
  v.scalar("internal_energy", internal_energy_);
  v.scalar("hourglass_energy", hourglass_energy_);
  v.scalar("plastic_work", plastic_work_);
  v.scalar("eroded_elements", eroded_elements_);
  v.scalar("detached_nodes", detached_nodes_);
  v.scalar("eroded_mass", eroded_mass_);
  v.scalar("eroded_kinetic", eroded_kinetic_);
  v.scalar("eroded_internal", eroded_internal_);
  v.scalar("eroded_hourglass", eroded_hourglass_);
  sv::vector3(v, "eroded_momentum", eroded_momentum_);
  v.scalar("boundary_absorbed", boundary_absorbed_);
  v.scalar("external_work", external_work_);
  v.scalar("coupling_work", coupling_work_);
  v.scalar("kinetic0", kinetic0_);
  v.scalar("internal0", internal0_);
}

}  // namespace awj::fem
