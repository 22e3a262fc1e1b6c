#include "protocol/participant_channel.hpp"

#include <unistd.h>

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
  socket_.set(zmq::sockopt::routing_id, name);
  socket_.connect(endpoint);
}

ParticipantChannel::~ParticipantChannel() = default;

void ParticipantChannel::send(const wire::Envelope& e, std::chrono::milliseconds timeout) {
  socket_.set(zmq::sockopt::sndtimeo, static_cast<int>(timeout.count()));
  zmq::message_t m = encode(e);
  if (!socket_.send(m, zmq::send_flags::none)) {
    throw Timeout("no coupler at " + endpoint_ + " accepted a message within " +
                  std::to_string(timeout.count() / 1000.0) + " s. Is the coupler running there?");
  }
}

wire::Envelope ParticipantChannel::receive(std::chrono::milliseconds timeout) {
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
      while (auto ev = monitor_.read()) {
        if (ev->event == ZMQ_EVENT_CONNECTED) connected_ = true;
        if (ev->event == ZMQ_EVENT_DISCONNECTED && connected_) {
          throw PeerLost("lost the connection to the coupler at " + endpoint_);
        }
      }
    }
  }
}

}  // namespace awj::protocol
