#pragma once
// What both ends of the coupling transport share: socket options, framing
// (one ZeroMQ frame = one serialised Envelope) and the connection monitor.
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

#include <zmq.hpp>

#include "protocol/coupling.pb.h"

namespace awj::protocol {

inline constexpr unsigned kProtocolVersion = 1;
/// The Hello capability of a participant that writes checkpoints and restarts from them.
inline constexpr const char* kCheckpointCapability = "checkpoint";

/// Socket settings, explicit rather than ZeroMQ's defaults (see docs/protocol.md).
struct ChannelOptions {
  std::chrono::milliseconds heartbeat_interval{1000};  // ZMTP PING period
  int heartbeat_misses = 5;         // peer declared lost after this many silent intervals
  int high_water_mark = 100;        // messages queued per peer before sends fail
  std::chrono::milliseconds linger{3000};  // how long close() still delivers queued messages
};

/// The connection to a peer is gone (process died, network lost, heartbeat timed out).
class PeerLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Nothing arrived within the allowed time.
class Timeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void apply_options(zmq::socket_t& s, const ChannelOptions& o);

zmq::message_t encode(const wire::Envelope& e);
wire::Envelope decode(const zmq::message_t& m);

/// One connect/disconnect event read from a socket monitor.
struct MonitorEvent {
  int event;  // ZMQ_EVENT_*
  int fd;     // the connection's file descriptor
};

/// Watches a socket's connections through ZeroMQ's monitor (inproc PAIR).
class ConnectionMonitor {
 public:
  ConnectionMonitor(zmq::context_t& ctx, zmq::socket_t& watched, const std::string& name);
  zmq::socket_t& socket() { return pair_; }
  /// Reads one pending event; call when the monitor socket polls readable.
  std::optional<MonitorEvent> read();

 private:
  zmq::socket_t pair_;
};

}  // namespace awj::protocol
