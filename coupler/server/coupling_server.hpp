#pragma once
// The coupler process: waits for the participants the case needs, hands each
// its part of the case, then runs the window loop (collect states, size the
// window, compute contact, send forces) until the end time, and records the
// per-window history. Any participant error or loss ends the run for all.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "coupler/contact/penalty_contact.hpp"
#include "coupler/contact/surface_support.hpp"
#include "coupler/coupling/window_policy.hpp"
#include "coupler/server/interface_from_wire.hpp"
#include "protocol/case.pb.h"
#include "protocol/coupler_channel.hpp"
#include "protocol/output/history_table.hpp"
#include "coupler/coupling/energy_balance.hpp"
#include "coupler/coupling/run_guards.hpp"

namespace awj::coupler {

struct ServerOptions {
  std::string endpoint;  // overrides the case's coupling.endpoint when not empty
  std::string out_dir = ".";
  bool quiet = false;
  bool restart = false;  // continue from <out_dir>/checkpoint/coupler.h5 (docs/protocol.md, "Checkpoint and restart")
};

class CouplingServer {
 public:
  CouplingServer(cases::Case c, ServerOptions options);
  /// Runs to the end; returns the exit code (0 done, 1 failure).
  int run();

 private:
  struct Peer {
    std::string id;
    wire::Role role;
    std::string name;
    bool has_state = false;
    wire::State state;
    std::string summary_json;
    bool lost = false;  // its connection closed: abort_run neither tells it nor waits for it
    bool checkpoints = false;  // lists the "checkpoint" capability
  };

  static const std::vector<std::string>& history_columns();  // coupler_history's, in row order
  void join();
  void collect_states();
  bool all_stated() const;
  void run_window();
  // Surface support (coupling_support.cpp): the reactions of the planes of
  // the last window, then this window's planes for the particles.
  void apply_support_reactions(const Peer* sph, double window);
  void send_support_planes(const Peer* sph, const Peer* fem, wire::Advance& to_sph);
  void stop_all(const std::string& reason);
  // Sends Error(reason) to every participant that joined and is not lost,
  // waits (2 s at most) until they and `refused` (a peer just answered with an Error, or
  // empty) have hung up, so that the message is read, and throws RunAborted.
  [[noreturn]] void abort_run(const std::string& reason, const std::string& refused = "");
  // abort_run for a participant whose connection is gone, with what showed it.
  [[noreturn]] void abort_lost(Peer& p, const std::string& evidence);
  void handle_stray(const protocol::Incoming& in);
  // Error{origin "coupler", reason} to `peer`; false when it is gone.
  bool send_error(const std::string& peer, const std::string& reason);
  Peer* find(const std::string& id);
  Peer* find(wire::Role role);
  void write_progress(bool force);
  void record_energy();  // from the States just collected, when both sides report an account
  void write_summary(bool ok, const std::string& why) const;
  std::string describe(const Peer& p) const;
  // Checkpoint and restart (coupling_checkpoint.cpp): whether the window
  // ending at window_end ends a checkpoint period; the coupler's own state
  // after that window, once every participant's State (and so its
  // checkpoint) is in; and that state back, before the participants rejoin.
  bool checkpoint_due(double window_end) const;
  void save_checkpoint(std::uint64_t window);
  void restore_checkpoint();
  std::string checkpoint_path() const;
  template <class Visitor>
  void visit_state(Visitor& v);

  cases::Case case_;
  ServerOptions options_;
  std::string endpoint_;
  std::chrono::milliseconds join_timeout_, silence_timeout_;
  double heartbeat_timeout_s_ = 0;  // silence after which the channel drops a peer (set by run())
  WindowPolicy policy_;
  ContactParameters contact_params_;
  std::unique_ptr<protocol::CouplerChannel> channel_;
  std::vector<Peer> peers_;
  std::vector<protocol::Incoming> early_;  // messages that arrived while others were still joining

  ParticleInterface particles_;
  SurfaceInterface surface_;
  SurfaceFromWire surface_from_wire_;
  PenaltyContact contact_;
  SurfaceSupport support_;
  static constexpr double kSupportedContactRadius = 0.5;  // of the radius sent, with surface support
  bool support_enabled_ = true;  // coupling.contact.surface_support
  // The planes sent with the last Advance, by node id: their reactions
  // arrive with the next State and act over the next window.
  // This window's planes: the wire ids of the nodes of plane e's patch,
  // support_node_id_[k] for k in [support_first_[e], support_first_[e + 1]),
  // and their shares (SupportPlanes).
  std::vector<std::uint32_t> support_first_{0};
  std::vector<long long> support_node_id_;
  std::vector<double> support_share_;
  std::vector<double> support_fx_, support_fy_, support_fz_;  // per local node, this window (N)
  double support_force_[3] = {0, 0, 0};  // their sum (N)
  double support_impulse_lost_ = 0;      // |impulse| whose nodes the surface no longer sent (N s)
  protocol::output::HistoryTable history_;
  CoupledEnergyBalance energy_;
  RunGuards guards_{GuardSettings{}};
  double stiffness_time_ = 0;  // of the last window's springs (WindowInputs::stiffness_time)
  double region_margin_ = 0;   // of the region sent to the particles participant; 0: unbounded (Welcome)
  unsigned long long particles_behind_total_ = 0;
  std::vector<std::string> warnings_;

  double time_ = 0;
  unsigned long long windows_ = 0;
  double next_flush_ = 0;
  double impulse_[3] = {0, 0, 0};  // time integral of the force on the surface
  double contact_work_ = 0;
  double peak_normal_force_ = 0;
  double contact_seconds_ = 0;
  double compute_seconds_[2] = {0, 0};  // sph, fem: sum of the compute times they report
  double coupler_seconds_ = 0;          // the coupler's own work per window, contact included
  double loop_seconds_ = 0;             // wall time of the window loop
  std::chrono::steady_clock::time_point started_, last_progress_;
  // Checkpoints: the regions of the last Advance (particles, surface), which
  // a restart's Welcome carries; the restored window and the wall time
  // before the restart (which the summary's wall time includes).
  wire::Box last_region_[2];
  std::uint64_t restart_window_ = 0;
  double wall_before_restart_ = 0;
  std::chrono::steady_clock::time_point last_checkpoint_;
};

}  // namespace awj::coupler
