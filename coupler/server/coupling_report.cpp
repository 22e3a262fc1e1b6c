// What the coupler server records: the per-window history's columns, the
// coupled energy balance, the progress line and the run summary.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "coupler/server/coupling_server.hpp"
#include "coupler/server/server_support.hpp"
#include "protocol/output/atomic_file.hpp"
#include "protocol/output/run_summary.hpp"

namespace awj::coupler {
namespace {

namespace po = protocol::output;

EnergyAccount account_from_wire(const wire::EnergyAccount& e) {
  return {e.kinetic(), e.internal(), e.dissipated(), e.supplied(), e.coupling_work(), e.other_work()};
}

}  // namespace

const std::vector<std::string>& CouplingServer::history_columns() {
  static const std::vector<std::string> columns = {
    "time", "window", "sph_substeps", "fem_substeps", "force_x", "force_y", "force_z",
    "normal_force_sum", "penalty_energy", "contact_work", "active_pairs", "particles_sent", "nodes_sent",
    "sph_compute_s", "fem_compute_s", "contact_compute_s", "coupler_work_s", "window_wall_s",
    // The coupled energy balance at the window's end (coupler/coupling/energy_balance.hpp).
    "jet_kinetic_energy", "jet_internal_energy", "jet_kinetic_energy_lost", "target_kinetic_energy",
    "target_internal_energy", "target_dissipated_energy", "target_energy_gained", "contact_energy",
    "energy_residual",
    // Particles behind a face by more than their radius (coupler/coupling/run_guards.hpp),
    // and the fastest particle of all (State.particles.max_speed) at the window's end.
    "particles_behind", "max_particle_speed",
    // Surface support (coupling_support.cpp): the reactions of the last
    // window's planes on the surface (part of force_x..z) and the planes sent.
    "support_force_x", "support_force_y", "support_force_z", "support_planes"};
  return columns;
}

void CouplingServer::record_energy() {
  const Peer* sph = find(wire::PARTICLES);
  const Peer* fem = find(wire::SURFACE);
  if (!sph || !fem || !sph->state.has_energy() || !fem->state.has_energy()) return;
  energy_.record(account_from_wire(sph->state.energy()), account_from_wire(fem->state.energy()));
}

void CouplingServer::write_progress(bool force) {
  const auto now = Clock::now();
  if (!force && now - last_progress_ < std::chrono::milliseconds(500)) return;
  last_progress_ = now;
  const double wall = wall_before_restart_ + seconds_since(started_);
  const double frac = time_ / case_.end_time();
  const double rate = windows_ / std::max(wall, 1e-9);
  const double eta = frac > 0 ? wall * (1 - frac) / frac : 0;
  char line[256];
  std::snprintf(line, sizeof line, "t = %.4e s  %5.1f %%  %7.0f windows/s  ETA %6.1f s  contact force %.4g N",
                time_, 100 * frac, rate, eta,
                history_.rows() ? std::hypot(history_.column(4).back(), history_.column(5).back(), history_.column(6).back()) : 0.0);
  std::string text = line;
  // What the participants say of themselves (State.progress), e.g. the depth.
  for (const auto& p : peers_)
    if (p.has_state && !p.state.progress().empty()) text += "  " + p.name + ": " + p.state.progress();
  try {
    po::atomic_write_text(options_.out_dir + "/progress.txt", text + "\n");
  } catch (const std::exception&) {
    // Progress is a courtesy; never fail a run over it.
  }
}

void CouplingServer::write_summary(bool ok, const std::string& why) const {
  po::RunSummary s;
  s.set("program", "coupler");
  s.set("case", case_.title());
  s.set("ok", ok);
  s.set("reason", why);
  s.set("endpoint", endpoint_);
  s.set("end_time", case_.end_time());
  s.set("time_reached", time_);
  s.set("windows", windows_);
  s.set("wall_seconds", wall_before_restart_ + seconds_since(started_));
  // Coupling overhead: the part of the loop's wall time that the slower
  // participant did not spend computing (docs/performance.md).
  auto& t = s.object("timing");
  t.set("window_loop_seconds", loop_seconds_);
  t.set("sph_compute_seconds", compute_seconds_[0]);
  t.set("fem_compute_seconds", compute_seconds_[1]);
  t.set("contact_seconds", contact_seconds_);
  t.set("coupler_work_seconds", coupler_seconds_);
  const double slowest = std::max(compute_seconds_[0], compute_seconds_[1]);
  t.set("coupling_overhead", loop_seconds_ > 0 ? 1 - slowest / loop_seconds_ : 0.0);
  t.set("seconds_per_window", windows_ ? loop_seconds_ / windows_ : 0.0);
  auto& k = s.object("results");
  k.set("impulse_on_surface", std::vector<double>{impulse_[0], impulse_[1], impulse_[2]});
  k.set("contact_work", contact_work_);
  k.set("peak_normal_force_sum", peak_normal_force_);
  if (energy_.started()) {
    // coupler/coupling/energy_balance.hpp; relative_error = residual / jet kinetic energy lost.
    auto& e = k.object("energy_balance");
    e.set("jet_kinetic_energy_lost", energy_.jet_kinetic_energy_lost());
    e.set("jet_internal_energy_gained", energy_.jet_internal_energy_gained());
    e.set("target_energy_gained", energy_.target_energy_gained());
    e.set("contact_energy", energy_.contact_energy());
    e.set("residual", energy_.residual());
    // Signed, against the energy the run brought (energy_scale), never 0.
    e.set("energy_scale", energy_.energy_scale());
    e.set("relative_error", energy_.relative_error());
    e.set("energy_growth", energy_.energy_growth());
    e.set("relative_growth", energy_.relative_growth());
  }
  k.set("particles_behind", particles_behind_total_);
  // docs/protocol.md, "Surface support": the impulse of planes whose face
  // nodes the surface participant no longer sent (eroded or out of its region).
  auto& support = k.object("surface_support");
  support.set("enabled", support_enabled_);
  support.set("impulse_lost", support_impulse_lost_);
  std::string warnings;
  for (const auto& w : warnings_) warnings += (warnings.empty() ? "" : "; ") + w;
  if (!warnings.empty()) s.set("warning", warnings);
  auto& parts = s.object("participants");
  for (const auto& p : peers_) parts.set(p.name, role_name(p.role));
  s.write(options_.out_dir + "/coupler_summary.json");
  // The participants' summaries as their Goodbye carried them, into the
  // coupler's folder: a run spread over machines has them all in one place.
  for (const auto& p : peers_) {
    if (p.summary_json.empty()) continue;
    std::string file = p.name;  // a name as a file name: letters, digits, '-', '_', '.' only
    for (char& ch : file)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.') ch = '_';
    const std::string dir = options_.out_dir + "/participants";
    std::filesystem::create_directories(dir);
    protocol::output::atomic_write_text(dir + "/" + file + "_summary.json",
                                        p.summary_json.back() == '\n' ? p.summary_json : p.summary_json + "\n");
  }
  if (!options_.quiet) std::cout << s.to_string() << "\n";
}

}  // namespace awj::coupler
