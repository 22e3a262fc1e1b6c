#pragma once
// The coupler's end of the transport: one ROUTER that every participant's
// DEALER connects to. It also tells which participant's connection dropped.
#include <chrono>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "protocol/channel.hpp"

namespace awj::protocol {

/// A message from a participant, identified by its ZeroMQ routing id.
struct Incoming {
  std::string peer;
  wire::Envelope envelope;
  std::string garbage;  // not empty: the frame was no Envelope, and why (envelope empty)
};

/// A participant's connection closed (crash, kill, heartbeat timeout).
struct Disconnected {
  std::string peer;
};

class CouplerChannel {
 public:
  CouplerChannel(const std::string& endpoint, const ChannelOptions& options);
  ~CouplerChannel();

  /// Next message or disconnect of a known peer; throws Timeout after `timeout`.
  std::variant<Incoming, Disconnected> receive(std::chrono::milliseconds timeout);
  /// Sends to one peer; throws PeerLost when that peer is not connected (ROUTER_MANDATORY).
  void send(const std::string& peer, const wire::Envelope& e);

  const std::string& endpoint() const { return endpoint_; }

 private:
  std::string endpoint_;
  zmq::context_t ctx_;
  zmq::socket_t socket_;
  ConnectionMonitor monitor_;
  std::map<int, std::string> peer_of_fd_;  // learnt from each message's source fd
  std::vector<int> pending_disconnects_;   // fds whose close is not reported yet
};

}  // namespace awj::protocol
