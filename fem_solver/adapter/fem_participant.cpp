#include "fem_solver/adapter/fem_participant.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>

#include "fem_solver/adapter/config_from_case.hpp"
#include "fem_solver/mesh_quality.hpp"
#include "fem_solver/solver_state.hpp"
#include "fem_solver/state_visit.hpp"
#include "protocol/output/checkpoint_archive.hpp"
#include "protocol/output/run_summary.hpp"
#include "protocol/region.hpp"

namespace awj::fem {

const std::vector<std::string> FemParticipant::kHistoryColumns = {
    "time", "substeps", "kinetic_energy", "internal_energy", "plastic_work", "hourglass_energy",
    "eroded_kinetic_energy", "eroded_internal_energy", "eroded_hourglass_energy", "boundary_absorbed_energy",
    "external_work", "energy_balance_error", "eroded_elements", "detached_nodes", "eroded_mass"};

FemParticipant::FemParticipant(std::string name, std::string out_dir)
    : SolverParticipant(std::move(name), "fem_solver", std::move(out_dir)) {}

void FemParticipant::configure(const wire::Welcome& w) {
  if (!w.has_surface_case()) throw std::runtime_error("the coupler sent no surface (fem) part of the case");
  begin(w);
  // A restart's output is that of its checkpoint (restore_model): nothing of t = 0 is written again.
  const bool restart = w.has_restart();
  const Config config = config_from_case(w.surface_case());
  solver_ = std::make_unique<Solver>(config);
  series_ = std::make_unique<protocol::output::SnapshotSeries>(out_dir(), "fem", protocol::output::Topology::Hexahedra);
  history_columns_ = kHistoryColumns;
  probe_ = config.penetration;
  johnson_cook_ = config.material.johnson_cook.enabled;
  if (probe_) {
    history_columns_.push_back("penetration_depth");
    through_depth_ = through_depth(solver_->nodes(), probe_->entry, probe_->direction);
    depth_max_ = -std::numeric_limits<double>::infinity();
    profile_path_ = out_dir() + "/fem_crater_profile.csv";
    profile_csv_ = "time,offset,depth\n";
    if (!restart) rewrite_crater_profile();
  }
  history_ = std::make_unique<protocol::output::HistoryTable>(out_dir() + "/" + name() + "_history.h5", history_columns_);
  momentum0_ = solver_->momentum();
  peak_wall_force_.assign(config.walls.size(), 0.0);
  connectivity_.clear();
  for (const auto& e : solver_->elements()) connectivity_.insert(connectivity_.end(), e.begin(), e.end());
  std::fprintf(stderr, "%s: %d nodes, %d hexahedra (%zu of them fully integrated), "
               "%zu surface faces, initial stable step %.4g s\n",
               name().c_str(), solver_->nodes().size(), solver_->num_elements(),
               solver_->fully_integrated_elements().size(), solver_->surface_faces().size(), solver_->stable_dt());
  if (config.max_time_level > 0) {
    // How the mixed time integration starts (fem_solver/time_levels.hpp).
    std::vector<int> per_level(config.max_time_level + 1, 0);
    for (unsigned char k : solver_->element_time_levels()) ++per_level[k];
    std::string levels;
    for (std::size_t k = 0; k < per_level.size(); ++k)
      levels += (k ? ", " : "") + std::to_string(per_level[k]) + " every " + std::to_string(1 << k);
    std::fprintf(stderr, "%s: mixed time integration, elements updated: %s step(s)\n", name().c_str(), levels.c_str());
  }
  Mesh mesh{solver_->nodes().x, solver_->nodes().y, solver_->nodes().z, solver_->elements()};
  quality_ = mesh_quality(mesh);
  std::fprintf(stderr, "%s: mesh quality (Verdict): largest edge ratio %.4g (element %d), smallest scaled Jacobian %.4g "
               "(element %d)\n", name().c_str(), quality_.max_edge_ratio, quality_.max_edge_ratio_element,
               quality_.min_scaled_jacobian, quality_.min_scaled_jacobian_element);
  if (!restart) {
    write_snapshot();
    append_history(0);
    history_->flush();
  }
}

template <class Visitor>
void FemParticipant::visit_state(Visitor& v) {
  auto solver = v.nested("solver");
  solver_->visit_state(solver);
  auto a = v.nested("adapter");
  a.scalar("last_snapshot_time", last_snapshot_time_);
  state_visit::same_size(a, "peak_wall_force", peak_wall_force_);
  state_visit::vector3(a, "momentum0", momentum0_);
  auto balance = a.nested("balance");
  balance_.visit_state(balance);
  a.scalar("balance_time", balance_time_);
  a.scalar("depth", depth_);
  a.scalar("depth_max", depth_max_);
  a.text("crater_profile_csv", profile_csv_);
}

void FemParticipant::save_model(protocol::output::CheckpointWriter& archive) const {
  protocol::output::CheckpointSaver saver(archive);
  const_cast<FemParticipant*>(this)->visit_state(saver);  // a saving visitor only reads
  history_->save(archive, "history");
  series_->save(archive, "snapshots");
}

void FemParticipant::restore_model(const protocol::output::CheckpointReader& archive) {
  protocol::output::CheckpointLoader loader(archive);
  visit_state(loader);
  history_->restore(archive, "history");
  series_->restore(archive, "snapshots");
  // The restarted coupler has no faces yet: the first State carries them again.
  sent_revision_ = -1;
  // The files as of the checkpoint, cutting off what a killed run wrote after it.
  history_->flush();
  if (probe_) rewrite_crater_profile();
}

void FemParticipant::write_state(wire::State& s, const wire::Box& region) {
  const Nodes& n = solver_->nodes();
  state_head(s, solver_->time(), solver_->stable_dt());
  // The energy account of energy_balance.hpp in the protocol's terms, as
  // append_history took it at this time.
  assert(balance_time_ == solver_->time());
  const EnergyBalance& e = balance_;
  wire::EnergyAccount& energy = *s.mutable_energy();
  energy.set_kinetic(e.kinetic);
  energy.set_internal(e.internal);
  energy.set_dissipated(e.hourglass + e.eroded_kinetic + e.eroded_internal + e.eroded_hourglass + e.boundary_absorbed);
  energy.set_coupling_work(solver_->coupling_work());
  energy.set_other_work(e.external_work - solver_->coupling_work());
  wire::SurfaceState& ss = *s.mutable_surface();
  // Nodes in the region, and every node of each face that has one there, so
  // that the coupler gets whole faces.
  const std::vector<int>& surface = solver_->surface_nodes();
  in_region_.assign(n.size(), 0);
  for (const auto& f : solver_->surface_faces()) {
    bool touched = false;
    for (int a : f) touched = touched || protocol::in_region(region, n.x[a], n.y[a], n.z[a]);
    if (touched) for (int a : f) in_region_[a] = 1;
  }
  sent_.clear();
  for (int i : surface) if (in_region_[i]) sent_.push_back(i);
  const int k = static_cast<int>(sent_.size());
  ss.mutable_node_id()->Reserve(k);
  ss.mutable_position()->Reserve(3 * k);
  ss.mutable_velocity()->Reserve(3 * k);
  ss.mutable_mass()->Reserve(k);
  for (int i : sent_) {
    ss.add_node_id(i);
    ss.add_position(n.x[i]); ss.add_position(n.y[i]); ss.add_position(n.z[i]);
    ss.add_velocity(n.vx[i]); ss.add_velocity(n.vy[i]); ss.add_velocity(n.vz[i]);
    ss.add_mass(n.mass[i]);
  }
  double vmax2 = 0;
  for (int i = 0; i < n.size(); ++i)
    if (!solver_->node_detached(i)) vmax2 = std::max(vmax2, n.vx[i] * n.vx[i] + n.vy[i] * n.vy[i] + n.vz[i] * n.vz[i]);
  ss.set_max_speed(std::sqrt(vmax2));
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int i : surface) {
    const double x[3] = {n.x[i], n.y[i], n.z[i]};
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], x[d]), hi[d] = std::max(hi[d], x[d]);
  }
  if (surface.empty()) std::fill(lo, lo + 3, 0.0), std::fill(hi, hi + 3, 0.0);  // everything eroded
  wire::Box& b = *ss.mutable_bounds();
  b.set_lo_x(lo[0]); b.set_lo_y(lo[1]); b.set_lo_z(lo[2]);
  b.set_hi_x(hi[0]); b.set_hi_y(hi[1]); b.set_hi_z(hi[2]);
  ss.set_face_revision(static_cast<unsigned long long>(solver_->surface_revision()));
  if (solver_->surface_revision() != sent_revision_) {
    for (const auto& f : solver_->surface_faces()) for (int a : f) ss.add_face_node(a);
    sent_revision_ = solver_->surface_revision();
  }
  s.set_progress(progress());
}

std::string FemParticipant::progress() const {
  char text[96];
  if (probe_) {
    std::snprintf(text, sizeof text, "depth %.3f mm, eroded %d elements", depth_ * 1e3, solver_->eroded_elements());
  } else {
    std::snprintf(text, sizeof text, "eroded %d elements", solver_->eroded_elements());
  }
  return text;
}

void FemParticipant::read_forces(const wire::Advance& a) {
  const std::vector<int>& nodes = sent_;
  if (a.force_size() != 3 * static_cast<int>(nodes.size())) {
    throw std::runtime_error("the coupler sent " + std::to_string(a.force_size()) + " force values for " +
                             std::to_string(nodes.size()) + " surface nodes; expected 3 per node");
  }
  solver_->clear_external_forces();
  Nodes& n = solver_->nodes_mutable();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    n.fx_ext[nodes[k]] = a.force(3 * k);
    n.fy_ext[nodes[k]] = a.force(3 * k + 1);
    n.fz_ext[nodes[k]] = a.force(3 * k + 2);
  }
}

int FemParticipant::advance_to(double t_end) {
  const int steps = timed([&] { return solver_->advance_to(t_end); });
  for (std::size_t w = 0; w < peak_wall_force_.size(); ++w) {
    peak_wall_force_[w] = std::max(peak_wall_force_[w], solver_->wall_force(static_cast<int>(w)).norm());
  }
  append_history(steps);
  if (snapshot_due(solver_->time())) {
    write_snapshot();
    history_->flush();
  }
  return steps;
}

void FemParticipant::write_snapshot() {
  if (solver_->time() == last_snapshot_time_) return;
  last_snapshot_time_ = solver_->time();
  const Nodes& n = solver_->nodes();
  const ElementState& e = solver_->element_state();
  const std::size_t nn = n.size(), ne = solver_->num_elements();
  displacement_.resize(3 * nn);
  velocity_.resize(3 * nn);
  for (std::size_t i = 0; i < nn; ++i) {
    displacement_[3 * i] = n.x[i] - n.x0[i];
    displacement_[3 * i + 1] = n.y[i] - n.y0[i];
    displacement_[3 * i + 2] = n.z[i] - n.z0[i];
    velocity_[3 * i] = n.vx[i];
    velocity_[3 * i + 1] = n.vy[i];
    velocity_[3 * i + 2] = n.vz[i];
  }
  stress_.resize(6 * ne);
  von_mises_.resize(ne);
  eroded_.resize(ne);
  for (std::size_t k = 0; k < ne; ++k) eroded_[k] = e.eroded[k] ? 1.0 : 0.0;
  for (std::size_t k = 0; k < ne; ++k) {
    const double s[6] = {e.sxx[k], e.syy[k], e.szz[k], e.sxy[k], e.syz[k], e.szx[k]};
    std::copy(s, s + 6, &stress_[6 * k]);
    // von Mises equivalent stress from the Cauchy stress components.
    von_mises_[k] = std::sqrt(0.5 * ((s[0] - s[1]) * (s[0] - s[1]) + (s[1] - s[2]) * (s[1] - s[2]) +
                                     (s[2] - s[0]) * (s[2] - s[0])) +
                              3 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
  }
  using F = protocol::output::Field;
  std::vector<F> fields{F{"displacement", displacement_.data(), nn, 3, F::Node},
                        F{"velocity", velocity_.data(), nn, 3, F::Node},
                        F{"stress", stress_.data(), ne, 6, F::Cell},
                        F{"von_mises", von_mises_.data(), ne, 1, F::Cell},
                        F{"plastic_strain", e.plastic_strain.data(), ne, 1, F::Cell},
                        F{"eroded", eroded_.data(), ne, 1, F::Cell}};
  if (johnson_cook_) {
    fields.push_back(F{"damage", e.damage.data(), ne, 1, F::Cell});
    fields.push_back(F{"temperature", e.temperature.data(), ne, 1, F::Cell});
  }
  series_->write(solver_->time(), n.x.data(), n.y.data(), n.z.data(), nn, connectivity_.data(), ne, fields);
  write_crater_profile();
}

void FemParticipant::write_crater_profile() {
  if (!probe_) return;
  crater_profile(solver_->nodes(), solver_->surface_faces(), *probe_, through_depth_, profile_);
  std::ostringstream rows;
  rows.precision(12);
  for (int i = 0; i < probe_->points; ++i) {
    rows << solver_->time() << ',' << profile_offset(*probe_, i) << ',' << profile_[i] << '\n';
  }
  profile_csv_ += rows.str();
  std::ofstream csv(profile_path_, std::ios::app);
  csv << rows.str();
  if (!csv) throw std::runtime_error("cannot append to " + profile_path_ + ": check the free space of the output folder");
}

void FemParticipant::rewrite_crater_profile() const {
  std::ofstream csv(profile_path_, std::ios::trunc);
  csv << profile_csv_;
  if (!csv) {
    throw std::runtime_error("cannot write " + profile_path_ +
                             " (the crater profile of fem.penetration): check that the output folder is writable");
  }
}

void FemParticipant::append_history(int substeps) {
  balance_ = solver_->energy_balance();
  balance_time_ = solver_->time();
  const EnergyBalance& b = balance_;
  if (probe_) {
    depth_ = depth_along_line(solver_->nodes(), solver_->surface_faces(), probe_->entry, probe_->direction,
                              through_depth_);
    depth_max_ = std::max(depth_max_, depth_);
  }
  const double row[] = {solver_->time(),
                        static_cast<double>(substeps),
                        b.kinetic,
                        b.internal,
                        b.plastic_work,
                        b.hourglass,
                        b.eroded_kinetic,
                        b.eroded_internal,
                        b.eroded_hourglass,
                        b.boundary_absorbed,
                        b.external_work,
                        b.relative_error(),
                        static_cast<double>(solver_->eroded_elements()),
                        static_cast<double>(solver_->detached_nodes()),
                        solver_->eroded_mass(),
                        depth_};  // only with a probe: history_columns_ then has it
  static_assert(std::size(row) == 16, "one value per kHistoryColumns entry, then penetration_depth");
  assert(kHistoryColumns.size() + 1 == std::size(row) && history_columns_.size() <= std::size(row));
  history_->append(std::span<const double>(row, history_columns_.size()));
}

double FemParticipant::eroded_volume() const {
  // Solver::eroded_mass() is that of the detached nodes, which lags the
  // elements (a node stays while one element holds it); an eroded element's
  // mass is rho V0, so rho V0 / rho = V0.
  const ElementState& e = solver_->element_state();
  double volume = 0;
  for (int k = 0; k < e.size(); ++k)
    if (e.eroded[k]) volume += e.volume0[k];
  return volume;
}

std::string FemParticipant::finish(bool ok, const std::string& why) {
  protocol::output::RunSummary s = summary_head(ok, why);
  if (solver_) {
    write_snapshot();
    history_->flush();
    const Eigen::Vector3d m = solver_->momentum();
    s.set("nodes", solver_->nodes().size());
    s.set("elements", solver_->num_elements());
    s.set("fully_integrated_elements", static_cast<long long>(solver_->fully_integrated_elements().size()));
    s.set("steps", solver_->steps());
    // One per element and update: steps x live elements at a single rate.
    s.set("element_updates", solver_->element_updates());
    s.set("time_reached", solver_->time());
    s.set("snapshots", static_cast<long long>(series_->count()));
    auto& r = s.object("results");
    r.set("momentum_initial", std::vector<double>{momentum0_.x(), momentum0_.y(), momentum0_.z()});
    r.set("momentum_final", std::vector<double>{m.x(), m.y(), m.z()});
    r.set("kinetic_energy_final", solver_->kinetic_energy());
    r.set("internal_energy_final", solver_->internal_energy());
    r.set("hourglass_energy_final", solver_->hourglass_energy());
    r.set("plastic_work", solver_->plastic_work());
    // The energy account (fem_solver/energy_balance.hpp) and what erosion took.
    const EnergyBalance b = solver_->energy_balance();
    const Eigen::Vector3d pe = solver_->eroded_momentum();
    r.set("kinetic_energy_initial", b.kinetic0);
    r.set("eroded_kinetic_energy", b.eroded_kinetic);
    r.set("eroded_internal_energy", b.eroded_internal);
    r.set("eroded_hourglass_energy", b.eroded_hourglass);
    r.set("boundary_absorbed_energy", b.boundary_absorbed);
    r.set("external_work", b.external_work);
    r.set("energy_balance_error", b.relative_error());
    r.set("eroded_elements", static_cast<long long>(solver_->eroded_elements()));
    r.set("detached_nodes", static_cast<long long>(solver_->detached_nodes()));
    r.set("eroded_mass", solver_->eroded_mass());
    r.set("eroded_momentum", std::vector<double>{pe.x(), pe.y(), pe.z()});
    r.set("eroded_volume", eroded_volume());
    auto& q = r.object("mesh_quality");  // of the initial mesh, fem_solver/mesh_quality.hpp
    q.set("max_edge_ratio", quality_.max_edge_ratio);
    q.set("max_edge_ratio_element", static_cast<long long>(quality_.max_edge_ratio_element));
    q.set("min_scaled_jacobian", quality_.min_scaled_jacobian);
    q.set("min_scaled_jacobian_element", static_cast<long long>(quality_.min_scaled_jacobian_element));
    if (probe_) {
      // depth_ is that of the last history row, at the final time.
      r.set("penetration_depth", depth_);
      r.set("penetration_depth_max", depth_max_);
      r.set("crater_volume", crater_volume(solver_->nodes(), solver_->surface_faces(), *probe_, through_depth_));
      if (probe_->footprint_radius > 0.0)
        r.set("mean_depth",
              mean_footprint_depth(solver_->nodes(), solver_->surface_faces(), *probe_, through_depth_));
    }
    std::vector<double> impulses;
    for (std::size_t w = 0; w < peak_wall_force_.size(); ++w) impulses.push_back(solver_->wall_impulse_normal(int(w)));
    r.set("wall_impulse_normal", impulses);
    r.set("wall_peak_force", peak_wall_force_);
  }
  return publish(s);
}

}  // namespace awj::fem
