#pragma once
// The SPH model's checkpoint state: the visit_state templates of the Solver
// and of the parts of it that evolve. One function per class lists its state
// for both directions (a visitor's `saving` tells which), so that what is
// saved and what is restored cannot drift apart. They are templates, defined
// here and not in the classes' own files, so that the physics library stays
// free of HDF5 and of protocol/: only the code that saves or restores a model
// (the adapter, the tests) includes this header, with the visitors of
// protocol/output/checkpoint_archive.hpp.
//
// A visitor has nested(name), array(key, std::vector<T>&), scalar(key, T&),
// text(key, std::string&) and `static constexpr bool saving`; loading gives
// a vector the saved length, and the checks below refuse a checkpoint whose
// sizes do not fit the model it is restored into (std::runtime_error).
//
// What is not saved, because it is rebuilt or overwritten before it is read:
// the configuration and the EOS (the model is made from the same Config), the
// wall particles' geometry, the neighbour grids (rebuilt below from the saved
// positions and the reach they were built for, which makes the same cells and
// slot order), and scratch buffers that each pass fills before reading
// (XSPH and shift displacements, the walls' slot fields, the
// grains' sums, the ballistic runs, per-thread wall sums, the removal mask,
// an inlet's layer materials).
#include <cstdint>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "sph_solver/fluid_dynamics.hpp"
#include "sph_solver/impact_record.hpp"
#include "sph_solver/jet_inlet.hpp"
#include "sph_solver/material_lottery.hpp"
#include "sph_solver/particles.hpp"
#include "sph_solver/solver.hpp"
#include "sph_solver/surface_planes.hpp"

namespace awj::sph {
namespace state_detail {

inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("SPH checkpoint: " + what + " does not fit this model (another case or version?)");
}

template <class T>
void require_size(const std::vector<T>& values, std::size_t n, const std::string& what) {
  require(values.size() == n, what + " has " + std::to_string(values.size()) + " entries, not " + std::to_string(n));
}

// A random engine through its standard text form (the complete state, in
// the classic locale so that no digit grouping can enter it).
template <class Visitor, class Engine>
void engine(Visitor& v, std::string_view key, Engine& e) {
  std::string text;
  if constexpr (Visitor::saving) {
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out << e;
    text = out.str();
    v.text(key, text);
  } else {
    v.text(key, text);
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    Engine restored;
    in >> restored;
    require(!in.fail(), "the random engine '" + std::string(key) + "'");
    e = restored;
  }
}

template <class Visitor>
void vector3(Visitor& v, std::string_view key, Eigen::Vector3d& x) {
  auto n = v.nested(key);
  n.scalar("x", x.x());
  n.scalar("y", x.y());
  n.scalar("z", x.z());
}

// A list of 3-vectors as one array of 3 values each.
template <class Visitor>
void vector3_list(Visitor& v, std::string_view key, std::vector<Eigen::Vector3d>& list) {
  std::vector<double> flat;
  if constexpr (Visitor::saving)
    for (const Eigen::Vector3d& x : list) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
  v.array(key, flat);
  if constexpr (!Visitor::saving) {
    require_size(flat, 3 * list.size(), std::string(key));
    for (std::size_t k = 0; k < list.size(); ++k) list[k] = {flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]};
  }
}

template <class Visitor>
void flux(Visitor& v, std::string_view key, Solver::Flux& f) {
  auto n = v.nested(key);
  n.scalar("count", f.count);
  n.scalar("mass", f.mass);
  n.scalar("kinetic_energy", f.kinetic_energy);
  n.scalar("internal_energy", f.internal_energy);
  vector3(n, "momentum", f.momentum);
}

// Every field of Particles is listed below: one added there must be added here.
static_assert(sizeof(Particles) == 25 * sizeof(std::vector<double>), "Particles has a field visit_state does not list");

}  // namespace state_detail

template <class Visitor>
void Particles::visit_state(Visitor& v) {
  v.array("id", id);
  v.array("material", material);
  v.array("surface_plane", surface_plane);
  v.array("x", x); v.array("y", y); v.array("z", z);
  v.array("vx", vx); v.array("vy", vy); v.array("vz", vz);
  v.array("ax", ax); v.array("ay", ay); v.array("az", az);
  v.array("fx_ext", fx_ext); v.array("fy_ext", fy_ext); v.array("fz_ext", fz_ext);
  v.array("rho", rho); v.array("drho_dt", drho_dt);
  v.array("e", e); v.array("de_dt", de_dt);
  v.array("p", p); v.array("c", c);
  v.array("mass", mass);
  v.array("h", h); v.array("h0", h0);
  v.array("radius", radius);
  if constexpr (!Visitor::saving) {
    state_detail::require_size(material, size(), "particles.material");
    state_detail::require_size(surface_plane, size(), "particles.surface_plane");
    for (std::vector<double>* field : double_fields()) state_detail::require_size(*field, size(), "a particle field");
  }
}

template <class Visitor>
void SurfacePlanes::visit_state(Visitor& v) {
  v.array("px", px); v.array("py", py); v.array("pz", pz);
  v.array("nx", nx); v.array("ny", ny); v.array("nz", nz);
  v.array("vx", vx); v.array("vy", vy); v.array("vz", vz);
  v.array("ax", ax); v.array("ay", ay); v.array("az", az);
  v.array("drho", drho); v.array("de", de); v.array("power", power);
  v.array("jx", jx); v.array("jy", jy); v.array("jz", jz);
  if constexpr (!Visitor::saving)
    for (auto* field : fields()) state_detail::require_size(*field, size(), "a surface plane field");
}

template <class Visitor>
void MaterialStream::visit_state(Visitor& v) {
  state_detail::engine(v, "engine", engine_);
  v.scalar("total", total_);
  v.scalar("abrasive", abrasive_);
}

template <class Visitor>
void InletEmitter::visit_state(Visitor& v) {
  v.scalar("layers", layers_);
  v.scalar("grains", grains_);
  state_detail::engine(v, "grain_engine", grain_engine_);
  auto stream = v.nested("stream");
  stream_.visit_state(stream);
}

template <class Visitor>
void ImpactRecord::visit_state(Visitor& v) {
  std::vector<std::int64_t> id;
  std::vector<double> time, speed, normal_speed, angle, x, y, z;
  if constexpr (Visitor::saving) {
    for (const Impact& m : impacts_) {
      id.push_back(m.id);
      time.push_back(m.time); speed.push_back(m.speed); normal_speed.push_back(m.normal_speed); angle.push_back(m.angle);
      x.push_back(m.position.x()); y.push_back(m.position.y()); z.push_back(m.position.z());
    }
  }
  v.array("id", id);
  v.array("time", time); v.array("speed", speed); v.array("normal_speed", normal_speed); v.array("angle", angle);
  v.array("x", x); v.array("y", y); v.array("z", z);
  if constexpr (!Visitor::saving) {
    for (const std::vector<double>* field : {&time, &speed, &normal_speed, &angle, &x, &y, &z})
      state_detail::require_size(*field, id.size(), "an impact field");
    impacts_.clear();
    seen_.clear();  // the ids of impacts_: each first contact is recorded once
    for (std::size_t k = 0; k < id.size(); ++k) {
      impacts_.push_back({time[k], id[k], speed[k], normal_speed[k], angle[k], Eigen::Vector3d(x[k], y[k], z[k])});
      seen_.insert(id[k]);
    }
  }
}

template <class Visitor>
void FluidDynamics::visit_state(Visitor& v) {
  // The fields the last compute_rates gathered in slot order: the surface
  // mirror (set_surface_planes, between steps) and the grains' forces read
  // them, and the velocities there are the prediction v*, which the state
  // after the step no longer holds.
  auto slots = v.nested("slots");
  FluidSlots& s = fluid_slots_;
  slots.array("vx", s.vx); slots.array("vy", s.vy); slots.array("vz", s.vz);
  slots.array("rho", s.rho); slots.array("c", s.c); slots.array("h", s.h); slots.array("mass", s.mass);
  slots.array("p", s.p); slots.array("p_over_rho2", s.p_over_rho2); slots.array("volume", s.volume);
  slots.array("slope", s.slope); slots.array("material", s.material);
  // Read by the time step, the XSPH pass, the half kicks and the passes that follow compute_rates.
  v.array("max_abs_mu", max_abs_mu_);
  v.array("ballistic", ballistic_);
  v.scalar("ballistic_count", ballistic_count_);
  v.array("wall_force", wall_force_);
  v.array("wall_power", wall_power_);
  v.scalar("h_max", h_max_);
  // Read by the particle shift of the next step's drift.
  v.array("concentration", concentration_);
  v.array("concentration_gx", concentration_gx_);
  v.array("concentration_gy", concentration_gy_);
  v.array("concentration_gz", concentration_gz_);
  if constexpr (!Visitor::saving) {
    for (const std::vector<double>* field : {&s.vy, &s.vz, &s.rho, &s.c, &s.h, &s.mass, &s.p_over_rho2, &s.volume, &s.slope, &s.material})
      state_detail::require_size(*field, s.vx.size(), "a slot field");
    state_detail::require_size(wall_force_, 3 * wall_power_.size(), "dynamics.wall_force");
    for (const std::vector<double>* field : {&concentration_gx_, &concentration_gy_, &concentration_gz_})
      state_detail::require_size(*field, concentration_.size(), "a concentration field");
  }
}

template <class Visitor>
void Solver::visit_state(Visitor& v) {
  namespace d = state_detail;
  {
    auto n = v.nested("particles");
    particles_.visit_state(n);
  }
  {
    auto n = v.nested("dynamics");
    dynamics_.visit_state(n);
  }
  {
    auto n = v.nested("planes");
    planes_.visit_state(n);
  }
  {
    // The walls' extrapolated pressure and density of the last evaluation
    // (the rest of them is geometry, from the Config).
    auto n = v.nested("walls");
    n.array("p", walls_.p);
    n.array("rho", walls_.rho);
  }
  std::int64_t inlet_count = static_cast<std::int64_t>(inlets_.size());
  v.scalar("inlet_count", inlet_count);
  d::require(inlet_count == static_cast<std::int64_t>(inlets_.size()), "the number of inlets");
  for (std::size_t k = 0; k < inlets_.size(); ++k) {
    auto n = v.nested("inlet" + std::to_string(k));
    inlets_[k].visit_state(n);
  }
  d::vector3_list(v, "wall_impulse", wall_impulse_);
  v.array("wall_work", wall_work_);
  v.scalar("external_work", external_work_);
  v.scalar("gravity_work", gravity_work_);
  v.scalar("surface_work", surface_work_);
  v.scalar("next_id", next_id_);
  d::flux(v, "emitted", emitted_);
  d::flux(v, "removed", removed_);
  d::vector3(v, "gravity", gravity_);
  v.scalar("time", time_);
  v.scalar("steps", steps_);
  v.scalar("rate_evaluations", rate_evaluations_);
  v.scalar("ballistic_evaluations", ballistic_evaluations_);
  // The grids' cells depend on the reach they were built for (the fluid's
  // from h before the last half kick changed it; the walls' only grows).
  double grid_reach = grid_.reach(), wall_grid_reach = wall_grid_.reach();
  v.scalar("grid_reach", grid_reach);
  v.scalar("wall_grid_reach", wall_grid_reach);
  if constexpr (!Visitor::saving) {
    const std::size_t n = particles_.size();
    d::require_size(walls_.p, walls_.size(), "walls.p");
    d::require_size(walls_.rho, walls_.size(), "walls.rho");
    d::require_size(wall_work_, config_.walls.size(), "wall_work");
    d::require_size(dynamics_.max_abs_mu(), n, "dynamics.max_abs_mu");
    d::require(dynamics_.ballistic().empty() || dynamics_.ballistic().size() == n, "dynamics.ballistic");
    d::require(dynamics_.wall_power().size() == config_.walls.size(), "dynamics.wall_power");
    for (const std::int32_t e : particles_.surface_plane)
      d::require(e < static_cast<std::int32_t>(planes_.size()), "a particle's surface plane");
    d::require(grid_reach > 0.0, "grid_reach");
    // No step has moved a particle since the grid was built on them (the
    // last rate evaluation): the same positions and reach give the same grid.
    grid_.build(particles_, grid_reach);
    if (wall_grid_reach > 0.0) wall_grid_.build(walls_.x.data(), walls_.y.data(), walls_.z.data(), walls_.size(), wall_grid_reach);
  }
}

}  // namespace awj::sph
