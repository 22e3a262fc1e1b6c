#include "coupler/server/coupling_server.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "coupler/server/server_support.hpp"
#include "protocol/case_file.hpp"

namespace awj::coupler {
namespace {

/// Thrown once the run has been ended for everybody; carries nothing more.
struct RunAborted {
  std::string reason;
};

std::chrono::milliseconds ms(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(std::llround(seconds * 1000)));
}

}  // namespace

CouplingServer::CouplingServer(cases::Case c, ServerOptions options)
    : case_(std::move(c)),
      options_(std::move(options)),
      endpoint_(options_.endpoint.empty() ? case_.coupling().endpoint() : options_.endpoint),
      join_timeout_(ms(case_.coupling().join_timeout())),
      silence_timeout_(ms(case_.coupling().silence_timeout())),
      history_(options_.out_dir + "/coupler_history.h5", history_columns()) {
  const auto& w = case_.coupling().window();
  policy_.largest_base = w.base() == cases::WindowPolicy::LARGEST_STABLE_STEP;
  policy_.scale = w.scale();
  policy_.max_window = w.has_max_window() ? w.max_window() : 0.0;
  const auto& k = case_.coupling().contact();
  policy_.approach_fraction = k.approach_fraction();
  contact_params_.penalty_scale = k.penalty_scale();
  contact_params_.damping_ratio = k.damping_ratio();
  contact_params_.solid_damping_ratio = k.solid_damping_ratio();
  contact_params_.fluid_particle_mass = k.stiffness_mass() == cases::Contact::PARTICLE_MASS;
  contact_params_.solid_particle_mass = k.solid_stiffness_mass() == cases::Contact::PARTICLE_MASS;
  contact_params_.spread_reaction = k.spread_reaction();
  contact_params_.friction = k.friction();
  support_enabled_ = k.surface_support();
  const auto& g = case_.coupling().guard();
  guards_ = RunGuards({g.energy_growth(), g.warn_only(), g.particles_behind(), g.step_collapse()});
}

CouplingServer::Peer* CouplingServer::find(const std::string& id) {
  for (auto& p : peers_) if (p.id == id) return &p;
  return nullptr;
}

CouplingServer::Peer* CouplingServer::find(wire::Role role) {
  for (auto& p : peers_) if (p.role == role) return &p;
  return nullptr;
}

std::string CouplingServer::describe(const Peer& p) const {
  return "'" + p.name + "' (" + role_name(p.role) + ")";
}

bool CouplingServer::send_error(const std::string& peer, const std::string& reason) {
  wire::Envelope e;
  e.mutable_error()->set_origin("coupler");
  e.mutable_error()->set_reason(reason);
  try {
    channel_->send(peer, e);
    return true;
  } catch (const std::exception&) {
    return false;  // that peer is the one that is gone
  }
}

void CouplingServer::abort_run(const std::string& reason, const std::string& refused) {
  std::cerr << "coupler: error: " << reason << "\n";
  std::vector<std::string> told;
  for (const auto& p : peers_)
    if (!p.lost && send_error(p.id, reason)) told.push_back(p.id);
  if (!refused.empty()) told.push_back(refused);
  // Stay until those told have hung up (or 2 s): a connection closed under a
  // message can lose it, and the participants must learn why the run ended.
  const auto deadline = Clock::now() + std::chrono::seconds(2);
  while (!told.empty() && Clock::now() < deadline) {
    try {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      auto got = channel_->receive(std::max(left, std::chrono::milliseconds(1)));
      if (auto* d = std::get_if<protocol::Disconnected>(&got)) std::erase(told, d->peer);
    } catch (const std::exception&) {
      break;
    }
  }
  throw RunAborted{reason};
}

void CouplingServer::abort_lost(Peer& p, const std::string& evidence) {
  p.lost = true;
  // The socket cannot tell a dead process from a dead link: both end in
  // silence past the heartbeat timeout, a closed connection or a send that
  // finds no route.
  abort_run("lost participant " + describe(p) + ": its connection was lost (its process ended or was killed, " +
            "or the network to it failed: " + evidence + ")");
}

void CouplingServer::handle_stray(const protocol::Incoming& in) {
  send_error(in.peer, "this coupler already runs a case with its participants; start another coupler on another endpoint");
}

void CouplingServer::join() {
  std::vector<wire::Role> needed;
  if (case_.has_sph()) needed.push_back(wire::PARTICLES);
  if (case_.has_fem()) needed.push_back(wire::SURFACE);
  const auto deadline = Clock::now() + join_timeout_;
  auto missing = [&] {
    std::string m;
    for (auto r : needed) if (!find(r)) m += std::string(m.empty() ? "" : ", ") + role_name(r);
    return m;
  };
  while (!missing().empty()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    std::variant<protocol::Incoming, protocol::Disconnected> got;
    try {
      if (left.count() <= 0) throw protocol::Timeout("");
      got = channel_->receive(left);
    } catch (const protocol::Timeout&) {
      abort_run("no " + missing() + " participant joined within " + std::to_string(join_timeout_.count() / 1000.0) +
                " s at " + endpoint_ + "; start it with '--connect " + endpoint_ + "' (sph_solver for particles, " +
                "fem_solver for surface) or raise coupling.join_timeout");
    }
    if (auto* d = std::get_if<protocol::Disconnected>(&got)) {
      if (Peer* p = find(d->peer)) {
        p->lost = true;
        abort_run("lost participant " + describe(*p) + " before the run started");
      }
      continue;
    }
    auto& in = std::get<protocol::Incoming>(got);
    // A refused participant is told why, and the run ends for all: a
    // participant started wrongly means the run is not the one asked for
    // (docs/protocol.md, "Errors").
    auto refuse = [&](const std::string& why) {
      send_error(in.peer, why);
      abort_run("refused a participant (" + in.peer + "): " + why, in.peer);
    };
    if (!in.garbage.empty()) refuse(in.garbage);
    if (Peer* p = find(in.peer)) {
      // A participant that joined early may already send its first State,
      // or give up (a case it cannot use): its Error ends the run with its
      // reason, before its hang-up would be taken for a lost connection.
      if (in.envelope.has_error()) abort_run("participant " + describe(*p) + " failed: " + in.envelope.error().reason());
      early_.push_back(std::move(in));
      continue;
    }
    if (!in.envelope.has_hello()) refuse("the first message must be Hello");
    const wire::Hello& h = in.envelope.hello();
    if (h.protocol_version() != protocol::kProtocolVersion) {
      refuse("protocol version " + std::to_string(h.protocol_version()) + " is not supported; this coupler speaks v" +
             std::to_string(protocol::kProtocolVersion));
    }
    if (std::find(needed.begin(), needed.end(), h.role()) == needed.end()) {
      refuse(std::string("case '") + case_.title() + "' has no " + role_name(h.role()) + " part");
    }
    if (find(h.role())) refuse(std::string("a ") + role_name(h.role()) + " participant has already joined");
    const bool checkpoints = std::find(h.capabilities().begin(), h.capabilities().end(),
                                       protocol::kCheckpointCapability) != h.capabilities().end();
    if (!checkpoints && (options_.restart || case_.coupling().has_checkpoint())) {
      refuse("participant '" + h.name() + "' cannot write checkpoints or restart from them (its Hello lists no \"" +
             protocol::kCheckpointCapability + "\" capability); " +
             (options_.restart ? "this run is a restart" : "remove coupling.checkpoint from the case"));
    }
    const std::string name = h.name().empty() ? in.peer : h.name();
    for (const Peer& p : peers_)
      if (p.name == name)
        refuse("a participant named '" + name + "' has already joined; give each participant its own name (--name)");
    Peer joined;
    joined.id = in.peer;
    joined.role = h.role();
    joined.name = name;
    joined.checkpoints = checkpoints;
    peers_.push_back(std::move(joined));
    wire::Envelope reply;
    wire::Welcome& w = *reply.mutable_welcome();
    w.set_protocol_version(protocol::kProtocolVersion);
    w.set_case_title(case_.title());
    w.set_end_time(case_.end_time());
    w.set_output_interval(case_.output_interval());
    if (h.role() == wire::PARTICLES) *w.mutable_particles_case() = case_.sph();
    if (h.role() == wire::SURFACE) {
      *w.mutable_surface_case() = case_.fem();
      try {
        protocol::embed_mesh_file(*w.mutable_surface_case());
      } catch (const protocol::CaseError& e) {
        abort_run(std::string("cannot send the mesh to ") + describe(peers_.back()) + ": " + e.what());
      }
    }
    w.mutable_region()->set_unbounded(true);
    if (options_.restart) {
      // The participants restore their checkpoint of that window and send the
      // State they sent then, for the region of the Advance before it.
      w.mutable_restart()->set_window(restart_window_);
      w.mutable_restart()->set_time(time_);
      *w.mutable_region() = last_region_[h.role() == wire::PARTICLES ? 0 : 1];
    }
    w.mutable_window_policy()->set_description(
        std::string("window = min(") + std::to_string(policy_.scale) + " x " +
        (policy_.largest_base ? "largest" : "smallest") + " stable step, contact approach limit, max_window, time left)");
    w.mutable_window_policy()->set_max_window(policy_.max_window);
    channel_->send(in.peer, reply);
    if (!options_.quiet) std::cerr << "coupler: " << describe(peers_.back()) << " joined\n";
  }
}

bool CouplingServer::all_stated() const {
  return std::all_of(peers_.begin(), peers_.end(), [](const Peer& p) { return p.has_state; });
}

void CouplingServer::collect_states() {
  for (auto& p : peers_) p.has_state = false;
  while (!all_stated()) {
    std::variant<protocol::Incoming, protocol::Disconnected> got;
    try {
      if (!early_.empty()) {
        got = std::move(early_.front());
        early_.erase(early_.begin());
      } else {
        got = channel_->receive(silence_timeout_);
      }
    } catch (const protocol::Timeout&) {
      std::string silent;
      for (const auto& p : peers_) if (!p.has_state) silent += (silent.empty() ? "" : ", ") + describe(p);
      abort_run("participant " + silent + " sent no state for " + std::to_string(silence_timeout_.count() / 1000.0) +
                " s (coupling.silence_timeout); it is hung or far too slow");
    }
    if (auto* d = std::get_if<protocol::Disconnected>(&got)) {
      if (Peer* p = find(d->peer)) {
        char silent[32];
        std::snprintf(silent, sizeof silent, "%g", heartbeat_timeout_s_);
        abort_lost(*p, std::string("no heartbeat for ") + silent + " s");
      }
      continue;
    }
    auto& in = std::get<protocol::Incoming>(got);
    Peer* p = find(in.peer);
    if (!p) {
      handle_stray(in);
      continue;
    }
    if (!in.garbage.empty()) abort_run("participant " + describe(*p) + " broke protocol v1: " + in.garbage);
    if (in.envelope.has_error()) {
      abort_run("participant " + describe(*p) + " failed: " + in.envelope.error().reason());
    }
    if (!in.envelope.has_state() || p->has_state) {
      abort_run("participant " + describe(*p) + " broke protocol v1: expected one State per window");
    }
    p->state = std::move(*in.envelope.mutable_state());
    p->has_state = true;
  }
  // Everybody must stand at the same time: the end of the window just done.
  for (const auto& p : peers_) {
    if (std::abs(p.state.time() - time_) > 1e-9 * std::max(time_, case_.end_time())) {
      abort_run("participant " + describe(p) + " reports time " + std::to_string(p.state.time()) +
                " s, but the window ended at " + std::to_string(time_) + " s; it must advance exactly to window_end");
    }
  }
}

void CouplingServer::stop_all(const std::string& reason) {
  wire::Envelope stop;
  stop.mutable_stop()->set_reason(reason);
  for (const auto& p : peers_) channel_->send(p.id, stop);
  std::size_t said = 0;
  while (said < peers_.size()) {
    std::variant<protocol::Incoming, protocol::Disconnected> got;
    try {
      got = channel_->receive(silence_timeout_);
    } catch (const protocol::Timeout&) {
      abort_run("a participant did not say Goodbye after Stop");
    }
    if (auto* d = std::get_if<protocol::Disconnected>(&got)) {
      Peer* p = find(d->peer);
      if (p && p->summary_json.empty()) {
        p->lost = true;
        abort_run("lost participant " + describe(*p) + " while stopping");
      }
      continue;
    }
    auto& in = std::get<protocol::Incoming>(got);
    Peer* p = find(in.peer);
    if (!p) continue;
    if (in.envelope.has_error()) abort_run("participant " + describe(*p) + " failed: " + in.envelope.error().reason());
    if (in.envelope.has_goodbye()) {
      p->summary_json = in.envelope.goodbye().summary_json();
      if (p->summary_json.empty()) p->summary_json = "{}";
      ++said;
    }
  }
}

int CouplingServer::run() {
  started_ = Clock::now();
  last_progress_ = started_ - std::chrono::seconds(1);
  last_checkpoint_ = started_;
  next_flush_ = case_.output_interval();
  if (options_.restart) {
    try {
      restore_checkpoint();
    } catch (const std::exception& e) {
      std::cerr << "coupler: refused restart: " << e.what() << "\n";
      return protocol::kExitBadInput;
    }
    // Said even when quiet: the log must tell a restarted run from a fresh one.
    std::cerr << "coupler: restarting after window " << restart_window_ << " at t = " << time_ << " s\n";
  }
  try {
    protocol::ChannelOptions copts;
    copts.heartbeat_interval = ms(case_.coupling().heartbeat_interval());
    heartbeat_timeout_s_ = 1e-3 * static_cast<double>(copts.heartbeat_interval.count()) * copts.heartbeat_misses;
    channel_ = std::make_unique<protocol::CouplerChannel>(endpoint_, copts);
    if (!options_.quiet) std::cerr << "coupler: listening on " << endpoint_ << "\n";
    join();
    collect_states();
    record_energy();
    while (time_ < case_.end_time() * (1 - 1e-12)) run_window();
    stop_all("end time reached");
    history_.flush();
    write_progress(true);
    write_summary(true, "end time reached");
    return 0;
  } catch (const RunAborted& a) {
    history_.flush();
    write_summary(false, a.reason);
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "coupler: error: " << e.what() << "\n";
    try {
      history_.flush();
      write_summary(false, e.what());
    } catch (...) {
    }
    return 1;
  }
}

}  // namespace awj::coupler
