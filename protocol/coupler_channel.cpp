#include "protocol/coupler_channel.hpp"

#include <stdexcept>

#include "protocol/endpoint.hpp"

namespace awj::protocol {

CouplerChannel::CouplerChannel(const std::string& endpoint, const ChannelOptions& options)
    : endpoint_(endpoint),
      ctx_(1),
      socket_(ctx_, zmq::socket_type::router),
      monitor_(ctx_, socket_, "coupler") {
  apply_options(socket_, options);
  // A send to a peer that is gone fails loudly instead of being dropped.
  socket_.set(zmq::sockopt::router_mandatory, 1);
  // ZeroMQ would take a port above 65535 modulo 65536 without a word.
  if (const std::string why = endpoint_problem(endpoint); !why.empty()) {
    throw std::invalid_argument("cannot bind the coupler to '" + endpoint + "': " + why);
  }
  try {
    socket_.bind(endpoint);
  } catch (const zmq::error_t& e) {
    throw std::runtime_error("cannot bind the coupler to " + endpoint + ": " + e.what() +
                             ". Is another coupler running there? Choose another port with --bind");
  }
}

CouplerChannel::~CouplerChannel() = default;

std::variant<Incoming, Disconnected> CouplerChannel::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto read_message = [&]() -> std::optional<Incoming> {
    zmq::message_t id, body;
    if (!socket_.recv(id, zmq::recv_flags::dontwait)) return std::nullopt;
    if (!id.more()) return std::nullopt;
    (void)socket_.recv(body);
    while (body.more()) (void)socket_.recv(body);  // v1 sends one frame; ignore extras
    std::string peer = id.to_string();
    const int fd = body.get(ZMQ_SRCFD);
    if (fd >= 0) peer_of_fd_[fd] = peer;
    try {
      return Incoming{peer, decode(body), ""};
    } catch (const std::runtime_error& e) {
      return Incoming{peer, {}, e.what()};
    }
  };
  while (true) {
    // Queued messages first: a peer's last words (Goodbye, Error) arrive
    // before the news that its connection closed.
    if (auto m = read_message()) return std::move(*m);
    while (auto ev = monitor_.read()) {
      if (ev->event == ZMQ_EVENT_DISCONNECTED) {
        if (auto m = read_message()) {
          pending_disconnects_.push_back(ev->fd);
          return std::move(*m);
        }
        pending_disconnects_.push_back(ev->fd);
      }
    }
    while (!pending_disconnects_.empty()) {
      const int fd = pending_disconnects_.front();
      pending_disconnects_.erase(pending_disconnects_.begin());
      auto it = peer_of_fd_.find(fd);
      if (it != peer_of_fd_.end()) {
        std::string peer = it->second;
        peer_of_fd_.erase(it);
        return Disconnected{peer};
      }
    }
    zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0}, {monitor_.socket().handle(), 0, ZMQ_POLLIN, 0}};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw Timeout("no message within " + std::to_string(timeout.count() / 1000.0) + " s");
    zmq::poll(items, 2, left);
  }
}

void CouplerChannel::send(const std::string& peer, const wire::Envelope& e) {
  zmq::message_t id(peer.data(), peer.size());
  zmq::message_t body = encode(e);
  try {
    if (!socket_.send(id, zmq::send_flags::sndmore) || !socket_.send(body, zmq::send_flags::none)) {
      throw PeerLost("participant '" + peer + "' cannot take more messages (high-water mark reached)");
    }
  } catch (const zmq::error_t& err) {
    throw PeerLost("participant '" + peer + "' is not connected: " + err.what());
  }
}

}  // namespace awj::protocol
