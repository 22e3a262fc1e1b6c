#include "protocol/participant_loop.hpp"

#include <iostream>
#include <optional>
#include <stdexcept>

#include "protocol/case_error.hpp"
#include "protocol/endpoint.hpp"
#include "protocol/participant_channel.hpp"

namespace awj::protocol {
namespace {

wire::Envelope error_envelope(const std::string& origin, const std::string& reason) {
  wire::Envelope e;
  e.mutable_error()->set_origin(origin);
  e.mutable_error()->set_reason(reason);
  return e;
}

}  // namespace

void Participant::save_checkpoint(std::uint64_t, double) {
  throw std::runtime_error(name() + " cannot write checkpoints (it does not list the capability \"" +
                           std::string(kCheckpointCapability) + "\")");
}

void Participant::restore_checkpoint(std::uint64_t, double) {
  throw std::runtime_error(name() + " cannot restart from a checkpoint (it does not list the capability \"" +
                           std::string(kCheckpointCapability) + "\")");
}

int run_participant(Participant& p, const ParticipantOptions& options) {
  const std::string me = p.name();
  ChannelOptions copts;
  copts.heartbeat_interval = options.heartbeat_interval;
  // A malformed endpoint is the user's input, not a crash (ZeroMQ throws on it).
  if (const std::string why = endpoint_problem(options.endpoint); !why.empty()) {
    std::cerr << me << ": error: the coupler's endpoint '" << options.endpoint << "': " << why << "\n";
    return kExitBadInput;
  }
  std::optional<ParticipantChannel> connected;
  try {
    connected.emplace(options.endpoint, me, copts);
  } catch (const std::exception& e) {
    std::cerr << me << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }
  ParticipantChannel& channel = *connected;
  auto fail = [&](const std::string& why, bool tell_coupler) {
    std::cerr << me << ": error: " << why << "\n";
    if (tell_coupler) {
      try {
        channel.send(error_envelope(me, why), std::chrono::milliseconds(2000));
      } catch (...) {
      }
    }
    try {
      p.finish(false, why);
    } catch (const std::exception& e) {
      std::cerr << me << ": error while writing final output: " << e.what() << "\n";
    }
    return 1;
  };

  wire::Welcome welcome;
  try {
    wire::Envelope hello;
    hello.mutable_hello()->set_protocol_version(kProtocolVersion);
    hello.mutable_hello()->set_role(p.role());
    hello.mutable_hello()->set_name(me);
    for (const auto& c : p.capabilities()) hello.mutable_hello()->add_capabilities(c);
    channel.send(hello, options.join_timeout);
    wire::Envelope answer = channel.receive(options.join_timeout);
    if (answer.has_error()) return fail("the coupler refused us: " + answer.error().reason(), false);
    if (!answer.has_welcome()) return fail("expected Welcome from the coupler, got another message", true);
    welcome = answer.welcome();
  } catch (const Timeout& t) {
    std::cerr << me << ": error: " << t.what() << " (waited for the coupler at " << options.endpoint
              << "; start it first, or check --connect)\n";
    return 1;
  } catch (const PeerLost& l) {
    std::cerr << me << ": error: " << l.what() << "\n";
    return 1;
  }

  try {
    p.configure(welcome);
  } catch (const std::exception& e) {
    return fail(std::string("cannot set up the model: ") + e.what(), true);
  }
  if (welcome.has_restart()) {
    try {
      p.restore_checkpoint(welcome.restart().window(), welcome.restart().time());
    } catch (const std::exception& e) {
      return fail(std::string("cannot restart: ") + e.what(), true);
    }
  }

  wire::Box region = welcome.region();
  try {
    // The participant's own work on a window: forces in, advance, output, state out.
    bool first = true;
    auto busy_since = std::chrono::steady_clock::now();
    while (true) {
      wire::Envelope out;
      p.write_state(*out.mutable_state(), region);
      out.mutable_state()->set_compute_seconds(
          first ? 0.0 : std::chrono::duration<double>(std::chrono::steady_clock::now() - busy_since).count());
      first = false;
      channel.send(out, options.silence_timeout);
      wire::Envelope in = channel.receive(options.silence_timeout);
      busy_since = std::chrono::steady_clock::now();
      if (in.has_advance()) {
        p.read_forces(in.advance());
        region = in.advance().region();
        p.advance_to(in.advance().window_end());
        if (in.advance().checkpoint()) p.save_checkpoint(in.advance().window(), in.advance().window_end());
      } else if (in.has_stop()) {
        wire::Envelope bye;
        bye.mutable_goodbye()->set_summary_json(p.finish(true, in.stop().reason()));
        channel.send(bye, std::chrono::milliseconds(5000));
        return 0;
      } else if (in.has_error()) {
        const std::string why = "the run was stopped: " + in.error().reason() + " (reported by " +
                                in.error().origin() + ")";
        return fail(why, false);
      } else {
        return fail("unexpected message from the coupler during the window loop", true);
      }
    }
  } catch (const PeerLost& l) {
    return fail(l.what(), false);
  } catch (const Timeout& t) {
    return fail(std::string(t.what()) + "; the coupler went silent", false);
  } catch (const std::exception& e) {
    return fail(e.what(), true);
  }
}

}  // namespace awj::protocol
