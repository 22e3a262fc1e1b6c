// Protocol v1 as a third-party participant meets it (docs/protocol.md): a
// hand-written participant talks to the real coupler program over ZeroMQ.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "protocol/participant_channel.hpp"
#include "run_support.hpp"

namespace awj::system_test {
namespace {

using namespace std::chrono_literals;

/// A coupler process on a small fem-only case, stopped at the end of the test.
class CouplerProcess {
 public:
  CouplerProcess(const std::string& name, int port) : endpoint_("tcp://127.0.0.1:" + std::to_string(port)) {
    const std::string out = fresh_out_dir(name);
    const std::string case_file = out + "/case.textproto";
    std::ofstream(case_file) << "end_time: 1e-6\ncoupling { join_timeout: 20 }\n"
                                "fem { mesh { x { min: 0 max: 1e-3 cells: 1 } y { min: 0 max: 1e-3 cells: 1 }"
                                " z { min: 0 max: 1e-3 cells: 1 } } }\n";
    pid_ = fork();
    if (pid_ == 0) {
      const std::string bin = std::string(AWJ_BIN_DIR) + "/coupler";
      execl(bin.c_str(), "coupler", "--case", case_file.c_str(), "--bind", endpoint_.c_str(), "--out", out.c_str(),
            "--quiet", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~CouplerProcess() {
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  const std::string& endpoint() const { return endpoint_; }

 private:
  std::string endpoint_;
  pid_t pid_;
};

wire::Envelope hello(unsigned version, wire::Role role) {
  wire::Envelope e;
  e.mutable_hello()->set_protocol_version(version);
  e.mutable_hello()->set_role(role);
  e.mutable_hello()->set_name("third_party");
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

}  // namespace
}  // namespace awj::system_test
