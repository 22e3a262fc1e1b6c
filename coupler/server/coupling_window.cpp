// One coupling window of the server: the guards on what the participants
// sent, the window's size, the contact, the forces out, the states back, the
// history row (docs/protocol.md, "Windows").
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "coupler/server/coupling_server.hpp"
#include "coupler/server/server_support.hpp"
#include "protocol/region.hpp"

namespace awj::coupler {

void CouplingServer::run_window() {
  const auto wall0 = Clock::now();
  Peer* sph = find(wire::PARTICLES);
  Peer* fem = find(wire::SURFACE);
  try {
    // Buffers keep their capacity from window to window.
    if (sph) particles_from_wire(sph->state.particles(), particles_);
    if (fem) surface_from_wire_.update(fem->state.surface(), surface_);
  } catch (const ProtocolViolation& v) {
    abort_run(std::string("a participant broke protocol v1: ") + v.what());
  }
  // With surface support the images hold the water about half a spacing
  // (the radius a particle is sent with) off the surface, and the penalty
  // springs there would bounce it: they start at half that radius, as the
  // backstop for what the images did not stop (docs/protocol.md).
  const double support_reach = sph && fem && support_enabled_ ? sph->state.particles().support_reach() : 0.0;
  const double radius_scale = support_reach > 0 ? kSupportedContactRadius : 1.0;
  if (radius_scale != 1.0)
    for (double& r : particles_.radius) r *= radius_scale;
  // Their reactions still cover the particle sent, and a fluid particle's
  // the patch of a support plane's (surface_support.hpp).
  contact_params_.reaction_radius_scale = 1.0 / radius_scale;
  contact_params_.fluid_patch_radius = SurfaceSupport::patch_radius(support_reach);  // 0 without support

  // The run-time guards on what the participants sent (docs/stability.md).
  if (auto why = RunGuards::non_finite(particles_, time_)) abort_run(*why);
  if (fem) {
    const auto& ids = fem->state.surface().node_id();
    if (auto why = RunGuards::non_finite(surface_, {ids.data(), static_cast<std::size_t>(ids.size())}, time_))
      abort_run(*why);
  }
  WindowInputs in;
  for (const auto& p : peers_) in.stable_steps.push_back(p.state.stable_dt());
  for (double s : in.stable_steps) {
    if (!(s > 0) || !std::isfinite(s)) abort_run("a participant reported an invalid stable step " + std::to_string(s));
  }
  if (auto why = guards_.collapsed_step(in.stable_steps, time_, [&](std::size_t i) { return describe(peers_[i]); }))
    abort_run(*why);
  double r_max = 0;
  for (const double r : particles_.radius) r_max = std::max(r_max, r);
  // The region must reach particles not sent yet: use the largest radius of all.
  if (sph) r_max = std::max(r_max, radius_scale * sph->state.particles().max_radius());
  const double surface_speed = fem ? fem->state.surface().max_speed() : 0.0;
  const double closing_speed = (sph ? sph->state.particles().max_speed() : 0.0) + surface_speed;
  in.stiffness_time = stiffness_time_;
  // Particles outside the region of the last Advance were not sent; they are
  // at least its margin from the surface's bounds (less their reach 2 r).
  // The surface support reaches further, to the particles' kernel support.
  const double reach = std::max(2 * r_max, support_reach);
  if (fem && sph && region_margin_ > 0 && closing_speed > 0)
    in.region_time = std::max(region_margin_ - reach, r_max) / closing_speed;
  if (fem && !surface_.mass.empty()) {
    const double lightest = *std::min_element(surface_.mass.begin(), surface_.mass.end());
    const ArrivalTimes arrival = arrival_times(particles_, lightest, surface_speed);
    in.approach_time = arrival.approach;
    if (arrival.stiffness > 0 && (in.stiffness_time == 0 || arrival.stiffness < in.stiffness_time))
      in.stiffness_time = arrival.stiffness;
  }
  in.time_left = case_.end_time() - time_;
  const WindowChoice choice = choose_window(policy_, in);
  const double dt = choice.window;
  apply_support_reactions(sph, dt);  // the last window's planes, over this one
  const bool checkpoint = checkpoint_due(time_ + dt);

  const auto c0 = Clock::now();
  const bool touching = sph && fem && particles_.size() > 0 && !surface_.faces.empty();
  const ContactResult* r = nullptr;
  if (touching) {
    try {
      r = &contact_.compute(particles_, surface_, contact_params_, dt, choice.reference);
    } catch (const std::invalid_argument& e) {
      abort_run(std::string("the contact refused what the participants sent: ") + e.what());
    }
  }
  const double contact_s = seconds_since(c0);
  contact_seconds_ += contact_s;
  stiffness_time_ = r ? r->stiffness_time : 0.0;
  if (r) {
    if (auto why = guards_.particles_behind(*r, time_ + dt / 2)) abort_run(*why);
    particles_behind_total_ += r->particles_behind;
  }

  wire::Envelope to_sph, to_fem;
  double total[3] = {0, 0, 0};
  double work = 0;
  if (sph) {
    wire::Advance& a = *to_sph.mutable_advance();
    a.set_window(windows_);
    a.set_window_start(time_);
    a.set_window_end(time_ + dt);
    a.set_checkpoint(checkpoint);
    if (r) {
      forces_to_wire(r->particle_fx, r->particle_fy, r->particle_fz, a);
    } else {
      a.mutable_force()->Resize(3 * static_cast<int>(particles_.size()), 0.0);
    }
    // Particles that can reach the surface before the next window ends.
    // At least a radius of travel, so that the region reach (above) of the
    // next window is never zero.
    send_support_planes(sph, fem, a);
    const double margin = reach + std::max(3 * closing_speed * dt, r_max);
    region_margin_ = margin;
    if (fem && fem->state.surface().has_bounds()) {
      *a.mutable_region() = protocol::grown(fem->state.surface().bounds(), margin);
    } else {
      *a.mutable_region() = protocol::bounding_box(surface_.x, surface_.y, surface_.z, margin);
    }
    last_region_[0] = a.region();
  }
  if (fem) {
    wire::Advance& a = *to_fem.mutable_advance();
    a.set_window(windows_);
    a.set_window_start(time_);
    a.set_window_end(time_ + dt);
    a.set_checkpoint(checkpoint);
    // The penalty forces and the support reactions.
    forces_to_wire(support_fx_, support_fy_, support_fz_, a);
    if (r) {
      auto& f = *a.mutable_force();
      for (std::size_t n = 0; n < surface_.node_count(); ++n) {
        f[3 * n] += r->node_fx[n];
        f[3 * n + 1] += r->node_fy[n];
        f[3 * n + 2] += r->node_fz[n];
      }
    }
    // Surface nodes near the particles; a face is whole when any of its nodes
    // is inside, so the region must reach one face extent further.
    const double margin = reach + 3 * closing_speed * dt + surface_from_wire_.max_face_extent();
    *a.mutable_region() = protocol::bounding_box(particles_.x, particles_.y, particles_.z, margin);
    last_region_[1] = a.region();
  }
  for (int i = 0; i < 3; ++i) total[i] = support_force_[i];
  if (r) {
    for (int i = 0; i < 3; ++i) total[i] += r->total_force_on_surface[i];
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      work += r->particle_fx[i] * particles_.vx[i] + r->particle_fy[i] * particles_.vy[i] + r->particle_fz[i] * particles_.vz[i];
    }
    for (std::size_t n = 0; n < surface_.node_count(); ++n) {
      work += r->node_fx[n] * surface_.vx[n] + r->node_fy[n] * surface_.vy[n] + r->node_fz[n] * surface_.vz[n];
    }
    work *= dt;
  }
  // Both participants advance concurrently under these forces.
  for (auto [peer, message] : {std::pair{sph, &to_sph}, std::pair{fem, &to_fem}}) {
    if (!peer) continue;
    try {
      channel_->send(peer->id, *message);
    } catch (const protocol::PeerLost& l) {
      abort_lost(*peer, l.what());
    }
  }

  const double coupler_work = seconds_since(wall0);  // conversion, window, contact, encoding, sends
  for (int i = 0; i < 3; ++i) impulse_[i] += total[i] * dt;
  contact_work_ += work;
  peak_normal_force_ = std::max(peak_normal_force_, r ? r->normal_force_sum : 0.0);
  const double t_start = time_;
  time_ += dt;
  ++windows_;

  collect_states();  // the window's end
  record_energy();
  const EnergyAccount& jet = energy_.jet();
  const EnergyAccount& target = energy_.target();
  const double row[] = {t_start, dt,
                        sph ? double(sph->state.substeps()) : 0.0, fem ? double(fem->state.substeps()) : 0.0,
                        total[0], total[1], total[2],
                        r ? r->normal_force_sum : 0.0, r ? r->penalty_energy : 0.0, contact_work_,
                        r ? double(r->active_pairs) : 0.0, double(particles_.size()), double(surface_.node_count()),
                        sph ? sph->state.compute_seconds() : 0.0, fem ? fem->state.compute_seconds() : 0.0,
                        contact_s, coupler_work, seconds_since(wall0),
                        jet.kinetic, jet.internal, energy_.jet_kinetic_energy_lost(), target.kinetic, target.internal,
                        target.dissipated, energy_.target_energy_gained(), energy_.contact_energy(), energy_.residual(),
                        r ? double(r->particles_behind) : 0.0, sph ? sph->state.particles().max_speed() : 0.0,
                        support_force_[0], support_force_[1], support_force_[2], double(support_first_.size() - 1)};
  history_.append(row);
  if (auto verdict = guards_.energy(energy_, time_)) {
    if (verdict->stop) abort_run(verdict->message);
    std::cerr << "coupler: warning: " << verdict->message << "\n";
    warnings_.push_back(verdict->message);
  }
  compute_seconds_[0] += row[13];
  compute_seconds_[1] += row[14];
  coupler_seconds_ += row[16];
  loop_seconds_ += row[17];
  // Once per output interval, and at a checkpoint: the files on disk as of it.
  const bool flush_due = time_ >= next_flush_;
  if (flush_due) next_flush_ += case_.output_interval();
  if (flush_due || checkpoint) history_.flush();
  if (checkpoint) save_checkpoint(windows_ - 1);
  write_progress(false);
}

}  // namespace awj::coupler
