#include "protocol/participant_channel.hpp"

#include <unistd.h>

#include <cstdio>
#include <random>
#include <stdexcept>

namespace awj::protocol {

ParticipantChannel::ParticipantChannel(const std::string& endpoint, const std::string& name,
                                       const ChannelOptions& options)
    : endpoint_(endpoint),
      ctx_(1),
      socket_(ctx_, zmq::socket_type::dealer),
      monitor_(ctx_, socket_, name + "-" + std::to_string(::getpid())) {
  apply_options(socket_, options);
  // Queue nothing toward a coupler that is not connected yet: sends wait instead.
  socket_.set(zmq::sockopt::immediate, 1);
  // A routing id of its own per connection, the name with this process's id
  // and a random tag: a ROUTER drops a second connection whose id is taken,
  // and the intruder would never hear why. The coupler checks the names of
  // Hello instead (docs/protocol.md).
  std::random_device random;
  char tag[16];
  std::snprintf(tag, sizeof tag, "%08x", static_cast<unsigned>(random()));
  socket_.set(zmq::sockopt::routing_id, name + "#" + std::to_string(::getpid()) + "-" + tag);
  try {
    socket_.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw std::invalid_argument("cannot connect to the coupler at '" + endpoint + "': " + e.what() +
                                ". Give an endpoint such as tcp://127.0.0.1:5555 or ipc:///tmp/awj.sock");
  }
}

ParticipantChannel::~ParticipantChannel() = default;

void ParticipantChannel::send(const wire::Envelope& e, std::chrono::milliseconds timeout) {
  // Wait for room to send while watching for the coupler's Error and for the
  // connection to drop: with ZMQ_IMMEDIATE a send to a coupler that is gone
  // would otherwise block for the whole timeout.
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  zmq::message_t m = encode(e);
  for (const auto& p : pending_) {
    if (p.has_error()) {
      throw PeerLost("the run was stopped: " + p.error().reason() + " (reported by " + p.error().origin() + ")");
    }
  }
  if (lost_) throw PeerLost("lost the connection to the coupler at " + endpoint_);
  while (true) {
    zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLOUT | ZMQ_POLLIN, 0},
                               {monitor_.socket().handle(), 0, ZMQ_POLLIN, 0}};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      throw Timeout("no coupler at " + endpoint_ + " accepted a message within " +
                    std::to_string(timeout.count() / 1000.0) + " s. Is the coupler running there?");
    }
    zmq::poll(items, 2, left);
    if (items[0].revents & ZMQ_POLLIN) {
      zmq::message_t in;
      (void)socket_.recv(in);
      wire::Envelope got = decode(in);
      if (got.has_error()) {
        throw PeerLost("the run was stopped: " + got.error().reason() + " (reported by " + got.error().origin() + ")");
      }
      pending_.push_back(std::move(got));
    }
    if (items[0].revents & ZMQ_POLLOUT) {
      if (socket_.send(m, zmq::send_flags::dontwait)) return;
    }
    if (items[1].revents & ZMQ_POLLIN) {
      check_monitor();
      if (lost_) return send(e, timeout);  // reports what the coupler said last
    }
  }
}

void ParticipantChannel::check_monitor() {
  while (auto ev = monitor_.read()) {
    if (ev->event == ZMQ_EVENT_CONNECTED) connected_ = true;
    if (ev->event == ZMQ_EVENT_DISCONNECTED && connected_) {
      // The coupler's last words (an Error naming the cause, or Stop) may
      // still be on their way into our queue: give them a moment.
      zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
      if (zmq::poll(&item, 1, std::chrono::milliseconds(300)) > 0 && (item.revents & ZMQ_POLLIN)) {
        zmq::message_t in;
        (void)socket_.recv(in);
        pending_.push_back(decode(in));
        lost_ = true;
        return;
      }
      throw PeerLost("lost the connection to the coupler at " + endpoint_);
    }
  }
}

wire::Envelope ParticipantChannel::receive(std::chrono::milliseconds timeout) {
  if (!pending_.empty()) {
    wire::Envelope e = std::move(pending_.front());
    pending_.pop_front();
    return e;
  }
  if (lost_) throw PeerLost("lost the connection to the coupler at " + endpoint_);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0}, {monitor_.socket().handle(), 0, ZMQ_POLLIN, 0}};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      throw Timeout("the coupler at " + endpoint_ + " sent nothing for " +
                    std::to_string(timeout.count() / 1000.0) + " s");
    }
    zmq::poll(items, 2, left);
    if (items[0].revents & ZMQ_POLLIN) {
      zmq::message_t m;
      (void)socket_.recv(m);
      return decode(m);
    }
    if (items[1].revents & ZMQ_POLLIN) {
      check_monitor();
      if (!pending_.empty()) return receive(timeout);
    }
  }
}

}  // namespace awj::protocol
