#include "protocol/channel.hpp"

#include <cstring>

namespace awj::protocol {

void apply_options(zmq::socket_t& s, const ChannelOptions& o) {
  const int ivl = static_cast<int>(o.heartbeat_interval.count());
  s.set(zmq::sockopt::heartbeat_ivl, ivl);
  s.set(zmq::sockopt::heartbeat_timeout, ivl * o.heartbeat_misses);
  s.set(zmq::sockopt::heartbeat_ttl, ivl * o.heartbeat_misses);
  s.set(zmq::sockopt::sndhwm, o.high_water_mark);
  s.set(zmq::sockopt::rcvhwm, o.high_water_mark);
  s.set(zmq::sockopt::linger, static_cast<int>(o.linger.count()));
}

zmq::message_t encode(const wire::Envelope& e) {
  zmq::message_t m(e.ByteSizeLong());
  if (!e.SerializeToArray(m.data(), static_cast<int>(m.size()))) {
    throw std::runtime_error("could not serialise a coupling message");
  }
  return m;
}

wire::Envelope decode(const zmq::message_t& m) {
  wire::Envelope e;
  if (!e.ParseFromArray(m.data(), static_cast<int>(m.size()))) {
    throw std::runtime_error("received a message that is not a coupling Envelope (" +
                             std::to_string(m.size()) + " bytes); is the peer speaking protocol v" +
                             std::to_string(kProtocolVersion) + "?");
  }
  return e;
}

ConnectionMonitor::ConnectionMonitor(zmq::context_t& ctx, zmq::socket_t& watched, const std::string& name)
    : pair_(ctx, zmq::socket_type::pair) {
  const std::string address = "inproc://monitor-" + name;
  if (zmq_socket_monitor(watched.handle(), address.c_str(),
                         ZMQ_EVENT_ACCEPTED | ZMQ_EVENT_CONNECTED | ZMQ_EVENT_DISCONNECTED) != 0) {
    throw std::runtime_error("cannot monitor the coupling socket: " + std::string(zmq_strerror(zmq_errno())));
  }
  pair_.connect(address);
}

std::optional<MonitorEvent> ConnectionMonitor::read() {
  zmq::message_t head, address;
  if (!pair_.recv(head, zmq::recv_flags::dontwait)) return std::nullopt;
  if (head.more()) (void)pair_.recv(address);
  // Frame 1: uint16 event id, uint32 value (the fd for these events).
  if (head.size() < 6) return std::nullopt;
  std::uint16_t ev;
  std::uint32_t value;
  std::memcpy(&ev, head.data(), 2);
  std::memcpy(&value, static_cast<const char*>(head.data()) + 2, 4);
  return MonitorEvent{ev, static_cast<int>(value)};
}

}  // namespace awj::protocol
