#pragma once
// The participant's side of protocol v1, written once for every solver:
// Hello -> Welcome -> (State -> Advance)* -> Stop -> Goodbye, or Error.
// A solver implements `Participant` (a thin adapter over its physics library);
// this loop owns the messages, the timeouts and the error handling.
#include <chrono>
#include <cstdint>
#include <string>

#include "protocol/coupling.pb.h"

namespace awj::protocol {

class Participant {
 public:
  virtual ~Participant() = default;
  virtual wire::Role role() const = 0;
  virtual std::string name() const = 0;
  virtual std::vector<std::string> capabilities() const { return {}; }
  /// Builds the model from the coupler's answer (case section, end time).
  virtual void configure(const wire::Welcome& welcome) = 0;
  /// Fills in the state at the current time; particles only send what lies in `region`.
  virtual void write_state(wire::State& state, const wire::Box& region) = 0;
  /// Takes the forces of the coming window (3 per entry of the last State).
  virtual void read_forces(const wire::Advance& advance) = 0;
  /// Advances to `t_end` exactly; returns the number of own steps taken.
  virtual int advance_to(double t_end) = 0;
  /// Writes final output; returns the run summary as JSON. `ok` false on error.
  virtual std::string finish(bool ok, const std::string& why) = 0;
  /// Checkpoint and restart (docs/protocol.md, "Checkpoint and restart"). A
  /// participant that overrides both lists "checkpoint" in capabilities().
  /// save_checkpoint runs after advance_to() of a window whose Advance asked
  /// for one (before write_state()) and makes everything the next window
  /// reads durable; restore_checkpoint runs after configure() when the
  /// Welcome restarts a run from that window, and puts it all back, so that
  /// the run goes on bit for bit as if it had not stopped.
  virtual void save_checkpoint(std::uint64_t window, double time);
  virtual void restore_checkpoint(std::uint64_t window, double time);
};

struct ParticipantOptions {
  std::string endpoint = "tcp://127.0.0.1:5555";
  std::chrono::milliseconds join_timeout{30000};     // coupler must answer Hello within this
  std::chrono::milliseconds silence_timeout{120000};  // longest wait for the coupler's next message
  std::chrono::milliseconds heartbeat_interval{1000};
};

/// Runs the participant to the end; returns the process exit code
/// (0 done, 1 failure or lost coupler, 2 a malformed endpoint or a case
/// refused by the coupler's checks).
int run_participant(Participant& p, const ParticipantOptions& options);

}  // namespace awj::protocol
