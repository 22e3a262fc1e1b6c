#include "sph_solver/adapter/sph_participant.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "protocol/output/run_summary.hpp"
#include "protocol/region.hpp"
#include "sph_solver/adapter/config_from_case.hpp"
#include "sph_solver/solver_state.hpp"

namespace awj::sph {
SphParticipant::SphParticipant(std::string name, std::string out_dir)
    : SolverParticipant(std::move(name), "sph_solver", std::move(out_dir)) {}

void SphParticipant::configure(const wire::Welcome& w) {
  if (!w.has_particles_case()) throw std::runtime_error("the coupler sent no particles (sph) part of the case");
  begin(w);
  std::vector<std::string> report;
  const Config config = config_from_case(w.particles_case(), &report);
  if (w.particles_case().has_cutting()) cutting_ = w.particles_case().cutting();
  solver_ = std::make_unique<Solver>(config);
  series_ = std::make_unique<protocol::output::SnapshotSeries>(out_dir(), "sph", protocol::output::Topology::Points);
  std::vector<std::string> columns = {"time", "particles", "mass", "kinetic_energy", "internal_energy",
                                      "momentum_x", "momentum_y", "momentum_z", "emitted_count", "emitted_mass",
                                      "removed_count", "removed_mass", "removed_momentum_x", "removed_momentum_y",
                                      "removed_momentum_z", "removed_kinetic_energy", "removed_internal_energy",
                                      "emitted_kinetic_energy", "emitted_internal_energy", "external_work"};
  for (std::size_t k = 0; k < config.walls.size(); ++k) {
    for (const char* q : {"force", "impulse"})
      for (const char* c : {"x", "y", "z"}) columns.push_back("wall" + std::to_string(k) + "_" + q + "_" + c);
    columns.push_back("wall" + std::to_string(k) + "_work");
  }
  history_ = std::make_unique<protocol::output::HistoryTable>(out_dir() + "/sph_history.h5", columns);
  momentum0_ = solver_->momentum();
  kinetic0_ = solver_->kinetic_energy();
  // kinetic + internal + dissipated - supplied at the start (the inlets may emit at t = 0).
  energy0_ = kinetic0_ + solver_->internal_energy() + solver_->removed().kinetic_energy +
             solver_->removed().internal_energy - solver_->emitted().kinetic_energy - solver_->emitted().internal_energy;
  for (const std::string& line : report) std::fprintf(stderr, "%s: %s\n", name().c_str(), line.c_str());
  std::fprintf(stderr, "%s: %zu particles, %.6g kg, %zu wall particles, initial stable step %.4g s (set by %s), seed %llu\n",
               name().c_str(), solver_->particles().size(), solver_->mass(), solver_->wall_particles().size(),
               solver_->stable_dt(),
               solver_->limiting_material() < 0 ? "none" : config.materials[solver_->limiting_material()].name.c_str(),
               static_cast<unsigned long long>(config.seed));
  // Which mass flows each jet form carries (docs/cases.md, "Jet forms").
  for (std::size_t j = 0; j < config.jets.size(); ++j) {
    const JetColumn& jet = config.jets[j];
    const double area = M_PI * jet.diameter * jet.diameter / 4;
    const double phi = jet.abrasive_volume_fraction;
    const double rho_w = config.water().reference_density();
    const double rho_a = config.has_abrasive() ? config.materials[kAbrasive].reference_density() : 0.0;
    std::fprintf(stderr, "%s: jet %zu: full-density column carries water %.6g kg/s, abrasive %.6g kg/s (rho A v), momentum flux %.6g N\n",
                 name().c_str(), j, rho_w * (1 - phi) * area * jet.speed, rho_a * phi * area * jet.speed,
                 ((1 - phi) * rho_w + phi * rho_a) * area * jet.speed * jet.speed);
  }
  for (std::size_t j = 0; j < solver_->inlets().size(); ++j) {
    const InletEmitter& e = solver_->inlets()[j];
    const JetInlet& in = config.inlets[j];
    char abrasive[96];
    if (config.has_grains())
      std::snprintf(abrasive, sizeof abrasive, "%.4g abrasive grains per layer",
                    in.abrasive_mass_flow * e.layer_period() / config.materials[kAbrasive].grain_mass());
    else
      std::snprintf(abrasive, sizeof abrasive, "abrasive count fraction %.4g", e.abrasive_count_fraction());
    std::fprintf(stderr, "%s: inlet %zu: emits water %.6g kg/s, abrasive %.6g kg/s: %zu sites per layer every %.4g s, "
                 "%s; full-density diameter %.4g m, disc %.4g m\n",
                 name().c_str(), j, in.water_mass_flow, in.abrasive_mass_flow, e.sites_per_layer(), e.layer_period(),
                 abrasive, e.equivalent_diameter(), in.diameter);
  }
  // A restart restores the history and the snapshot index of the run it
  // continues (restore_model): the t = 0 snapshot would rewrite the index
  // with one entry, and the t = 0 row is in the restored history already.
  if (w.has_restart()) return;
  write_snapshot();
  append_history();
}

template <class Visitor>
void SphParticipant::visit_outputs(Visitor& v) {
  auto impacts = v.nested("impacts");
  impacts_.visit_state(impacts);
  v.scalar("peak_pressure", peak_pressure_);
  v.scalar("peak_pressure_time", peak_pressure_time_);
  v.scalar("last_snapshot_time", last_snapshot_time_);
  // Of the model as configure() made it, so the same on a restart; saved all
  // the same, so that the summary never depends on that.
  state_detail::vector3(v, "momentum0", momentum0_);
  v.scalar("kinetic0", kinetic0_);
  v.scalar("energy0", energy0_);
  // The energies of the last history row, which the next State sends.
  v.scalar("kinetic", kinetic_);
  v.scalar("internal", internal_);
  v.scalar("energy_time", energy_time_);
}

void SphParticipant::save_model(protocol::output::CheckpointWriter& archive) const {
  const protocol::output::CheckpointSaver sph = protocol::output::CheckpointSaver(archive).nested("sph");
  auto solver = sph.nested("solver");
  const_cast<Solver&>(*solver_).visit_state(solver);  // the saver only reads
  auto outputs = sph.nested("adapter");
  const_cast<SphParticipant&>(*this).visit_outputs(outputs);
  history_->save(archive, "sph.history");
  series_->save(archive, "sph.snapshots");
}

void SphParticipant::restore_model(const protocol::output::CheckpointReader& archive) {
  const protocol::output::CheckpointLoader sph = protocol::output::CheckpointLoader(archive).nested("sph");
  auto solver = sph.nested("solver");
  solver_->visit_state(solver);
  auto outputs = sph.nested("adapter");
  visit_outputs(outputs);
  history_->restore(archive, "sph.history");
  series_->restore(archive, "sph.snapshots");
}

void SphParticipant::append_history() {
  const Eigen::Vector3d m = solver_->momentum();
  const Solver::Flux& in = solver_->emitted();
  const Solver::Flux& out = solver_->removed();
  kinetic_ = solver_->kinetic_energy();
  internal_ = solver_->internal_energy();
  energy_time_ = solver_->time();
  row_ = {solver_->time(), static_cast<double>(solver_->particles().size()), solver_->mass(),
          kinetic_, internal_, m.x(), m.y(), m.z(),
          static_cast<double>(in.count), in.mass, static_cast<double>(out.count), out.mass,
          out.momentum.x(), out.momentum.y(), out.momentum.z(), out.kinetic_energy,
          out.internal_energy, in.kinetic_energy, in.internal_energy, solver_->external_work()};
  for (std::size_t k = 0; k < solver_->config().walls.size(); ++k) {
    const Eigen::Vector3d f = solver_->wall_force(k), j = solver_->wall_impulse(k);
    row_.insert(row_.end(), {f.x(), f.y(), f.z(), j.x(), j.y(), j.z(), solver_->wall_work(k)});
  }
  history_->append(row_);
}

void SphParticipant::write_state(wire::State& s, const wire::Box& region) {
  const Particles& p = solver_->particles();
  state_head(s, solver_->time(), solver_->stable_dt());
  // Energy account: removed particles took their energy away, inlets brought
  // theirs; the walls' work (what their dummy particles make up, solver.hpp)
  // is booked with gravity's as other work. The kinetic and internal energy
  // are those append_history summed at this time.
  assert(energy_time_ == solver_->time());
  const Solver::Flux& in = solver_->emitted();
  const Solver::Flux& out = solver_->removed();
  wire::EnergyAccount& energy = *s.mutable_energy();
  energy.set_kinetic(kinetic_);
  energy.set_internal(internal_);
  energy.set_dissipated(out.kinetic_energy + out.internal_energy);
  energy.set_supplied(in.kinetic_energy + in.internal_energy);
  energy.set_coupling_work(solver_->external_work() + solver_->surface_work());
  energy.set_other_work(solver_->gravity_work() + solver_->wall_work());
  wire::ParticleState& ps = *s.mutable_particles();
  sent_.clear();
  double vmax2 = 0, rmax = 0, hmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    vmax2 = std::max(vmax2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    rmax = std::max(rmax, p.radius[i]);
    hmax = std::max(hmax, p.h[i]);
    if (protocol::in_region(region, p.x[i], p.y[i], p.z[i])) sent_.push_back(static_cast<int>(i));
  }
  ps.set_max_speed(std::sqrt(vmax2));
  ps.set_max_radius(rmax);
  // Surface support: the planes of the particles within the kernel's support
  // of the surface (2 h), and a radius more for what a particle closes in a
  // window (the coupler's approach limit); then what the last window's planes
  // gave their particles.
  ps.set_support_reach(2 * hmax + rmax);
  const SurfacePlanes& planes = solver_->surface_planes();
  ps.mutable_support_impulse()->Reserve(3 * static_cast<int>(planes.size()));
  for (std::size_t e = 0; e < planes.size(); ++e) {
    ps.add_support_impulse(planes.jx[e]);
    ps.add_support_impulse(planes.jy[e]);
    ps.add_support_impulse(planes.jz[e]);
  }
  const int n = static_cast<int>(sent_.size());
  const bool grains = solver_->config().has_grains();
  ps.mutable_id()->Reserve(n);
  ps.mutable_position()->Reserve(3 * n);
  ps.mutable_velocity()->Reserve(3 * n);
  for (int i : sent_) {
    ps.add_id(p.id[i]);
    ps.add_position(p.x[i]); ps.add_position(p.y[i]); ps.add_position(p.z[i]);
    ps.add_velocity(p.vx[i]); ps.add_velocity(p.vy[i]); ps.add_velocity(p.vz[i]);
    ps.add_mass(p.mass[i]);
    ps.add_radius(p.radius[i]);
    if (grains) ps.add_solid(p.material[i] == kAbrasive);  // a grain is a rigid solid (docs/protocol.md)
  }
}

void SphParticipant::read_forces(const wire::Advance& a) {
  if (a.force_size() != 3 * static_cast<int>(sent_.size())) {
    throw std::runtime_error("the coupler sent " + std::to_string(a.force_size()) + " force values for " +
                             std::to_string(sent_.size()) + " particles; expected 3 per particle");
  }
  solver_->clear_external_forces();
  Particles& p = solver_->particles_mutable();
  for (std::size_t k = 0; k < sent_.size(); ++k) {
    const int i = sent_[k];
    p.fx_ext[i] = a.force(3 * k);
    p.fy_ext[i] = a.force(3 * k + 1);
    p.fz_ext[i] = a.force(3 * k + 2);
  }
  const int planes = a.support_particle_size();
  if (a.support_point_size() != 3 * planes || a.support_normal_size() != 3 * planes ||
      a.support_velocity_size() != 3 * planes) {
    throw std::runtime_error("the coupler sent " + std::to_string(planes) + " support planes with " +
                             std::to_string(a.support_point_size()) + " point, " +
                             std::to_string(a.support_normal_size()) + " normal and " +
                             std::to_string(a.support_velocity_size()) + " velocity values; expected 3 per plane");
  }
  planes_.clear();
  for (int k = 0; k < planes; ++k) {
    const std::uint32_t entry = a.support_particle(k);
    if (entry >= sent_.size()) {
      throw std::runtime_error("the coupler sent a support plane for entry " + std::to_string(entry) + " of " +
                               std::to_string(sent_.size()) + " particles");
    }
    auto vec = [&](const auto& field) { return Eigen::Vector3d(field.Get(3 * k), field.Get(3 * k + 1), field.Get(3 * k + 2)); };
    planes_.push_back({static_cast<std::size_t>(sent_[entry]), vec(a.support_point()), vec(a.support_normal()),
                       vec(a.support_velocity())});
  }
  solver_->set_surface_planes(planes_);
  record_impacts(a);
}

void SphParticipant::record_impacts(const wire::Advance& a) {
  // An abrasive particle touches the target when its support plane is within
  // its contact radius or, without one, the penalty contact pushes it: then
  // the push's direction is the surface's normal (friction 0, the default)
  // and the surface is taken at rest (its speed is mm/s against the jet's
  // hundreds of m/s). Its velocity is that at the window's start.
  const Particles& p = solver_->particles();
  if (!solver_->config().has_abrasive()) return;
  std::vector<int>& plane_of = plane_of_;
  plane_of.assign(sent_.size(), -1);  // keeps its capacity from window to window
  for (int k = 0; k < a.support_particle_size(); ++k) plane_of[a.support_particle(k)] = k;
  for (std::size_t k = 0; k < sent_.size(); ++k) {
    const int i = sent_[k];
    if (p.material[i] != kAbrasive) continue;
    const Eigen::Vector3d x(p.x[i], p.y[i], p.z[i]), v(p.vx[i], p.vy[i], p.vz[i]);
    if (const int e = plane_of[k]; e >= 0) {
      const Eigen::Vector3d point(a.support_point(3 * e), a.support_point(3 * e + 1), a.support_point(3 * e + 2));
      const Eigen::Vector3d n(a.support_normal(3 * e), a.support_normal(3 * e + 1), a.support_normal(3 * e + 2));
      const Eigen::Vector3d w(a.support_velocity(3 * e), a.support_velocity(3 * e + 1), a.support_velocity(3 * e + 2));
      if ((x - point).dot(n) < p.radius[i]) impacts_.touch(a.window_start(), p.id[i], x, v, n, w);
      continue;
    }
    const Eigen::Vector3d f(a.force(3 * k), a.force(3 * k + 1), a.force(3 * k + 2));
    if (f.squaredNorm() > 0) impacts_.touch(a.window_start(), p.id[i], x, v, f.normalized(), Eigen::Vector3d::Zero());
  }
}

int SphParticipant::advance_to(double t_end) {
  const int steps = timed([&] { return solver_->advance_to(t_end); });
  const double pmax = solver_->max_pressure();
  if (pmax > peak_pressure_) {
    peak_pressure_ = pmax;
    peak_pressure_time_ = solver_->time();
  }
  append_history();
  // Snapshot at the first window end at or after each output time.
  if (snapshot_due(solver_->time())) {
    write_snapshot();
    history_->flush();
  }
  return steps;
}

void SphParticipant::write_snapshot() {
  const Particles& p = solver_->particles();
  if (solver_->time() == last_snapshot_time_) return;
  last_snapshot_time_ = solver_->time();
  const std::size_t n = p.size();
  scratch_.resize(3 * n);
  material_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    scratch_[3 * i] = p.vx[i];
    scratch_[3 * i + 1] = p.vy[i];
    scratch_[3 * i + 2] = p.vz[i];
    material_[i] = p.material[i];
  }
  using F = protocol::output::Field;
  series_->write(solver_->time(), p.x.data(), p.y.data(), p.z.data(), n, nullptr, 0,
                 {F{"velocity", scratch_.data(), n, 3, F::Node}, F{"density", p.rho.data(), n, 1, F::Node},
                  F{"pressure", p.p.data(), n, 1, F::Node}, F{"internal_energy", p.e.data(), n, 1, F::Node},
                  F{"mass", p.mass.data(), n, 1, F::Node}, F{"smoothing_length", p.h.data(), n, 1, F::Node},
                  F{"material", material_.data(), n, 1, F::Node}});
}

std::string SphParticipant::finish(bool ok, const std::string& why) {
  protocol::output::RunSummary s = summary_head(ok, why);
  if (solver_) {
    write_snapshot();
    history_->flush();
    const Eigen::Vector3d m = solver_->momentum();
    s.set("particles", static_cast<long long>(solver_->particles().size()));
    s.set("steps", solver_->steps());
    // One per particle and rate evaluation; of them, those that skipped the
    // pair loops (sph.numerics.ballistic_skip).
    s.set("particle_evaluations", solver_->rate_evaluations());
    s.set("ballistic_evaluations", solver_->ballistic_evaluations());
    s.set("time_reached", solver_->time());
    s.set("snapshots", static_cast<long long>(series_->count()));
    auto& r = s.object("results");
    r.set("momentum_initial", std::vector<double>{momentum0_.x(), momentum0_.y(), momentum0_.z()});
    r.set("momentum_final", std::vector<double>{m.x(), m.y(), m.z()});
    r.set("kinetic_energy_initial", kinetic0_);
    r.set("kinetic_energy_final", solver_->kinetic_energy());
    r.set("internal_energy_final", solver_->internal_energy());
    r.set("external_work", solver_->external_work());
    r.set("gravity_work", solver_->gravity_work());
    // The balance of the State's EnergyAccount since the start, J: the change
    // of kinetic + internal + dissipated less supplied, coupling work and
    // other work, which only the time integration leaves nonzero.
    const Solver::Flux& in = solver_->emitted();
    const Solver::Flux& out = solver_->removed();
    const double now = solver_->kinetic_energy() + solver_->internal_energy() + out.kinetic_energy +
                       out.internal_energy - in.kinetic_energy - in.internal_energy;
    r.set("surface_work", solver_->surface_work());
    r.set("energy_error", now - energy0_ - solver_->external_work() - solver_->surface_work() - solver_->gravity_work() -
                              solver_->wall_work());
    if (cutting_) {
      // The jet made from the cutting conditions (jet_conditions.hpp).
      const JetConditions jet = jet_conditions(cutting_inputs(*cutting_, solver_->config()));
      auto& c = r.object("cutting");
      c.set("pump_pressure", cutting_->pump_pressure());
      c.set("water_velocity", jet.water_velocity);
      c.set("water_mass_flow", jet.water_mass_flow);
      c.set("mixture_velocity", jet.mixture_velocity);
      c.set("abrasive_mass_flow", jet.abrasive_mass_flow);
      c.set("abrasive_volume_fraction", jet.abrasive_volume_fraction);
      c.set("traverse_speed", cutting_->traverse_speed());
    }
    r.set("removed_momentum", std::vector<double>{solver_->removed().momentum.x(), solver_->removed().momentum.y(),
                                                  solver_->removed().momentum.z()});
    r.set("emitted_momentum", std::vector<double>{solver_->emitted().momentum.x(), solver_->emitted().momentum.y(),
                                                  solver_->emitted().momentum.z()});
    r.set("peak_pressure", peak_pressure_);
    r.set("peak_pressure_time", peak_pressure_time_);
    r.set("seed", static_cast<long long>(solver_->config().seed));
    r.set("mass_final", solver_->mass());
    r.set("emitted_count", solver_->emitted().count);
    r.set("emitted_mass", solver_->emitted().mass);
    r.set("removed_count", solver_->removed().count);
    r.set("removed_mass", solver_->removed().mass);
    const int limiting = solver_->limiting_material();
    r.set("time_step_set_by", limiting < 0 ? std::string("none") : solver_->config().materials[limiting].name);
    std::vector<double> impulse, work;
    for (std::size_t k = 0; k < solver_->config().walls.size(); ++k) {
      const Eigen::Vector3d j = solver_->wall_impulse(k);
      impulse.insert(impulse.end(), {j.x(), j.y(), j.z()});
      work.push_back(solver_->wall_work(k));
    }
    if (!impulse.empty()) r.set("wall_impulse", impulse);
    if (!work.empty()) r.set("wall_work", work);
    if (solver_->config().has_abrasive()) write_impacts(r.object("abrasive_impacts"));
  }
  return publish(s);
}

void SphParticipant::write_impacts(protocol::output::RunSummary& out) const {
  // Every first contact in sph_impacts.csv; in the summary, their means and
  // histograms of speed (0 to the fastest) and of angle to the surface (0-90 deg).
  const std::vector<Impact>& all = impacts_.impacts();
  std::ofstream csv(out_dir() + "/sph_impacts.csv");
  csv.precision(10);
  csv << "time,id,speed,normal_speed,angle_deg,x,y,z\n";
  std::vector<double> speed, angle;
  double sum_speed = 0, sum_normal = 0, sum_angle = 0, fastest = 0;
  for (const Impact& m : all) {
    csv << m.time << ',' << m.id << ',' << m.speed << ',' << m.normal_speed << ',' << m.angle << ','
        << m.position.x() << ',' << m.position.y() << ',' << m.position.z() << '\n';
    speed.push_back(m.speed);
    angle.push_back(m.angle);
    sum_speed += m.speed;
    sum_normal += m.normal_speed;
    sum_angle += m.angle;
    fastest = std::max(fastest, m.speed);
  }
  const double n = static_cast<double>(all.size());
  out.set("count", static_cast<long long>(all.size()));
  out.set("mean_speed", n > 0 ? sum_speed / n : 0.0);
  out.set("mean_normal_speed", n > 0 ? sum_normal / n : 0.0);
  out.set("mean_angle_deg", n > 0 ? sum_angle / n : 0.0);
  if (cutting_) {
    const JetConditions jet = jet_conditions(cutting_inputs(*cutting_, solver_->config()));
    out.set("mixture_velocity", jet.mixture_velocity);
    out.set("mean_normal_speed_over_mixture_velocity", n > 0 ? sum_normal / n / jet.mixture_velocity : 0.0);
  }
  constexpr int kBins = 10;
  auto put = [&](const char* key, const Histogram& h) {
    auto& o = out.object(key);
    o.set("edges", h.edges);
    std::vector<double> counts(h.counts.begin(), h.counts.end());
    o.set("counts", counts);
  };
  put("speed_histogram", histogram(speed, 0.0, fastest > 0 ? fastest : 1.0, kBins));
  put("angle_histogram", histogram(angle, 0.0, 90.0, kBins));
}

}  // namespace awj::sph
