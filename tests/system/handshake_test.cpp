// Protocol v1 as a third-party participant meets it (docs/protocol.md): a
// hand-written participant talks to the real coupler program over ZeroMQ.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "../fem/gmsh_test_mesh.hpp"
#include "protocol/participant_channel.hpp"
#include "run_support.hpp"

namespace awj::system_test {
namespace {

using namespace std::chrono_literals;

const char* kFemOnly = "end_time: 1e-6\ncoupling { join_timeout: 20 }\n"
                       "fem { mesh { x { min: 0 max: 1e-3 cells: 1 } y { min: 0 max: 1e-3 cells: 1 }"
                       " z { min: 0 max: 1e-3 cells: 1 } } }\n";
const char* kCoupled = "end_time: 1e-7\ncoupling { join_timeout: 20 }\n"
                       "sph { jet { tip { x: 0 y: 0 z: 1e-4 } direction { x: 0 y: 0 z: -1 }"
                       " diameter: 4e-4 length: 4e-4 speed: 100 spacing: 1e-4 } }\n"
                       "fem { mesh { x { min: -1e-3 max: 1e-3 cells: 2 } y { min: -1e-3 max: 1e-3 cells: 2 }"
                       " z { min: -1e-3 max: 0 cells: 1 } } }\n";

/// A coupler process on a small case (fem-only by default), stopped at the end of the test.
class CouplerProcess {
 public:
  CouplerProcess(const std::string& name, int port, const char* text = kFemOnly)
      : endpoint_("tcp://127.0.0.1:" + std::to_string(port)), out_(fresh_out_dir(name)) {
    const std::string& out = out_;
    const std::string case_file = out + "/case.textproto";
    std::ofstream(case_file) << text;
    pid_ = fork();
    if (pid_ == 0) {
      const std::string bin = std::string(AWJ_BIN_DIR) + "/coupler";
      execl(bin.c_str(), "coupler", "--case", case_file.c_str(), "--bind", endpoint_.c_str(), "--out", out.c_str(),
            "--quiet", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~CouplerProcess() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  const std::string& endpoint() const { return endpoint_; }
  const std::string& out() const { return out_; }
  /// The coupler's exit code once it has exited within `limit`, -1 if it is still running.
  int exit_code_within(std::chrono::milliseconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(20ms);
    }
    return -1;
  }

 private:
  std::string endpoint_, out_;
  pid_t pid_;
};

wire::Envelope hello(unsigned version, wire::Role role, const std::string& name = "third_party") {
  wire::Envelope e;
  e.mutable_hello()->set_protocol_version(version);
  e.mutable_hello()->set_role(role);
  e.mutable_hello()->set_name(name);
  return e;
}

TEST(Handshake, CouplerRefusesAnotherProtocolVersionWithAReason) {
  CouplerProcess coupler("handshake_version", 25120);
  protocol::ParticipantChannel ch(coupler.endpoint(), "third_party", {});
  ch.send(hello(2, wire::SURFACE), 10s);
  const wire::Envelope answer = ch.receive(10s);
  ASSERT_TRUE(answer.has_error());
  EXPECT_NE(answer.error().reason().find("protocol version 2 is not supported; this coupler speaks v1"),
            std::string::npos)
      << answer.error().reason();
}

TEST(Handshake, CouplerRefusesARoleTheCaseHasNoPartFor) {
  CouplerProcess coupler("handshake_role", 25121);
  protocol::ParticipantChannel ch(coupler.endpoint(), "third_party", {});
  ch.send(hello(1, wire::PARTICLES), 10s);
  const wire::Envelope answer = ch.receive(10s);
  ASSERT_TRUE(answer.has_error());
  EXPECT_NE(answer.error().reason().find("has no particles part"), std::string::npos) << answer.error().reason();
}

TEST(Handshake, WelcomeCarriesTheCaseSectionEndTimeAndAnUnboundedRegion) {
  CouplerProcess coupler("handshake_welcome", 25122);
  protocol::ParticipantChannel ch(coupler.endpoint(), "third_party", {});
  ch.send(hello(1, wire::SURFACE), 10s);
  const wire::Envelope answer = ch.receive(10s);
  ASSERT_TRUE(answer.has_welcome());
  const wire::Welcome& w = answer.welcome();
  EXPECT_EQ(w.protocol_version(), 1u);
  EXPECT_DOUBLE_EQ(w.end_time(), 1e-6);
  ASSERT_TRUE(w.has_surface_case());
  EXPECT_EQ(w.surface_case().mesh().x().cells(), 1);
  EXPECT_DOUBLE_EQ(w.surface_case().material().density(), 7860);  // default filled in by the coupler
  EXPECT_TRUE(w.region().unbounded());
}

// Nothing read by path on a participant's machine: the Welcome carries the
// Gmsh file's text with the case, byte for byte.
TEST(Handshake, WelcomeCarriesTheMeshFileWithTheCase) {
  const std::string mesh = fresh_out_dir("handshake_mesh_file") + "/two_cubes.msh";
  std::ofstream(mesh) << fem::test::kTwoCubesMsh;
  const std::string text = "end_time: 1e-6\ncoupling { join_timeout: 20 }\nfem { gmsh { file: \"" + mesh + "\" } }\n";
  CouplerProcess coupler("handshake_mesh", 25126, text.c_str());
  protocol::ParticipantChannel ch(coupler.endpoint(), "third_party", {});
  ch.send(hello(1, wire::SURFACE), 10s);
  const wire::Envelope answer = ch.receive(10s);
  ASSERT_TRUE(answer.has_welcome()) << (answer.has_error() ? answer.error().reason() : "");
  EXPECT_EQ(answer.welcome().surface_case().gmsh().file(), mesh);
  EXPECT_EQ(answer.welcome().surface_case().gmsh().content(), fem::test::kTwoCubesMsh);
}

// A participant started wrongly means the run is not the one asked for:
// the refused one is told why, the one that joined is told the run ended,
// and the coupler exits 1 within 2 s (it waited for the join timeout, 20 s;
// the acceptance bound of issue "Swap and spread" is 2 s, plus 1 s for the
// processes to end here).
TEST(Handshake, ARefusedParticipantEndsTheRunForAllWithinTwoSeconds) {
  // A coupled case: the coupler still waits for its particles participant
  // when a second surface participant comes.
  CouplerProcess coupler("handshake_refusal_ends", 25123, kCoupled);
  protocol::ParticipantChannel plate(coupler.endpoint(), "plate", {});
  plate.send(hello(1, wire::SURFACE), 10s);
  ASSERT_TRUE(plate.receive(10s).has_welcome());
  protocol::ParticipantChannel wrong(coupler.endpoint(), "wrong", {});
  wrong.send(hello(1, wire::SURFACE, "wrong"), 10s);
  const auto refused_at = std::chrono::steady_clock::now();
  const wire::Envelope answer = wrong.receive(10s);
  ASSERT_TRUE(answer.has_error());
  EXPECT_NE(answer.error().reason().find("a surface participant has already joined"), std::string::npos)
      << answer.error().reason();
  try {
    const wire::Envelope told = plate.receive(5s);
    ASSERT_TRUE(told.has_error());
    EXPECT_NE(told.error().reason().find("refused a participant"), std::string::npos) << told.error().reason();
  } catch (const protocol::PeerLost& e) {
    EXPECT_NE(std::string(e.what()).find("refused a participant"), std::string::npos) << e.what();
  }
  EXPECT_EQ(coupler.exit_code_within(3s), 1);
  EXPECT_LT(std::chrono::steady_clock::now() - refused_at, 3s);
}

// A participant that has joined and then cannot go on (a case it cannot
// use) sends an Error while the coupler still waits for the others: the
// run ends with its reason, not as a lost connection when it hangs up.
TEST(Handshake, AJoinedParticipantsErrorBeforeTheRunStartsEndsItWithItsReason) {
  CouplerProcess coupler("handshake_error_while_joining", 25127, kCoupled);
  protocol::ParticipantChannel plate(coupler.endpoint(), "plate", {});
  plate.send(hello(1, wire::SURFACE, "plate"), 10s);
  ASSERT_TRUE(plate.receive(10s).has_welcome());
  wire::Envelope e;
  e.mutable_error()->set_origin("plate");
  e.mutable_error()->set_reason("the case's fem section has no box mesh");
  plate.send(e, 10s);
  EXPECT_EQ(coupler.exit_code_within(3s), 1);
  const std::string summary = read_text(coupler.out() + "/coupler_summary.json");
  EXPECT_NE(summary.find("participant 'plate' (surface) failed: the case's fem section has no box mesh"),
            std::string::npos)
      << summary;
}

// Two participants with one name: the second is heard (each connection has
// a routing id of its own) and refused by name, instead of being dropped
// by the ROUTER and waiting 30 s in silence.
TEST(Handshake, ASecondParticipantWithATakenNameIsRefusedByName) {
  CouplerProcess coupler("handshake_taken_name", 25124, kCoupled);
  protocol::ParticipantChannel first(coupler.endpoint(), "twin", {});
  first.send(hello(1, wire::SURFACE, "twin"), 10s);
  ASSERT_TRUE(first.receive(10s).has_welcome());
  protocol::ParticipantChannel second(coupler.endpoint(), "twin", {});
  second.send(hello(1, wire::PARTICLES, "twin"), 10s);
  const wire::Envelope answer = second.receive(10s);
  ASSERT_TRUE(answer.has_error());
  EXPECT_NE(answer.error().reason().find("a participant named 'twin' has already joined"), std::string::npos)
      << answer.error().reason();
  EXPECT_EQ(coupler.exit_code_within(3s), 1);
}

// A frame that is no Envelope gets an Error, not a coupler that exits mute.
TEST(Handshake, AGarbageFrameIsAnsweredWithAnErrorAndEndsTheRun) {
  CouplerProcess coupler("handshake_garbage", 25125);
  zmq::context_t ctx(1);
  zmq::socket_t raw(ctx, zmq::socket_type::dealer);
  raw.set(zmq::sockopt::routing_id, std::string("garbage#1"));
  raw.set(zmq::sockopt::rcvtimeo, 10000);
  raw.connect(coupler.endpoint());
  const std::string junk = "\xff\xff\xff not protobuf";
  raw.send(zmq::buffer(junk), zmq::send_flags::none);
  zmq::message_t reply;
  ASSERT_TRUE(raw.recv(reply));
  wire::Envelope e;
  ASSERT_TRUE(e.ParseFromArray(reply.data(), static_cast<int>(reply.size())));
  ASSERT_TRUE(e.has_error());
  EXPECT_NE(e.error().reason().find("not a coupling Envelope"), std::string::npos) << e.error().reason();
  raw.close();
  EXPECT_EQ(coupler.exit_code_within(3s), 1);
}

}  // namespace
}  // namespace awj::system_test
