// participants/sphere_stream.py, a particles participant written from
// docs/protocol.md alone, takes the place of sph_solver against the real
// fem_solver on cases/free_jet_momentum (a free plate: no fixed nodes, no
// walls, no gravity): its rigid spheres bounce off the plate, and the
// impulse they lost is the impulse the plate's nodes received.
//
// Reference: the contact's forces on a particle and on the nodes under it
// sum to zero, and both sides hold them over the same window; the spheres
// feel nothing else, and the plate's element forces sum to zero.
// Tolerance 1e-12 of the spheres' initial momentum: the spheres' update is
// exact for a constant force, so what is left is the
// round-off (1e-16 relative each) of sums of a few hundred forces over tens
// of windows: 2e-15 measured. A 0.1 % error in the spheres' velocity update
// shows as 2e-3.
#include <gtest/gtest.h>

#include <cmath>

#include "python_participant.hpp"

namespace awj::system_test {
namespace {

constexpr double kRelativeTolerance = 1e-12;

TEST(PythonSphereStream, AgainstTheFemSolverTheImpulseTheSpheresLostIsTheImpulseThePlateReceived) {
  const std::string out = fresh_out_dir("python_sphere_stream");
  const PythonRun r = run_with_python_participant(source_path("cases/free_jet_momentum.textproto"), out, 25412,
                                                  "coupler,fem_solver", "sphere_stream.py");
  ASSERT_EQ(r.coupled.exit_code, 0) << r.coupled.output << r.participant.output;
  ASSERT_EQ(r.participant.exit_code, 0) << r.participant.output;

  const std::string spheres = out + "/participants/sphere_stream_summary.json";
  EXPECT_EQ(read_text(spheres), read_text(out + "/sphere_stream_summary.json"));
  const auto p0s = json_numbers(spheres, "momentum_initial"), p1s = json_numbers(spheres, "momentum_final");
  const auto received = json_numbers(spheres, "impulse_received");
  const auto p0f = json_numbers(out + "/fem_solver_summary.json", "momentum_initial");
  const auto p1f = json_numbers(out + "/fem_solver_summary.json", "momentum_final");
  ASSERT_EQ(p0s.size(), 3u);
  ASSERT_EQ(p0f.size(), 3u);
  double scale = 0, lost = 0, mismatch = 0, own = 0;
  for (int i = 0; i < 3; ++i) {
    scale += p0s[i] * p0s[i];
    lost += std::pow(p0s[i] - p1s[i], 2);
    mismatch += std::pow((p0s[i] - p1s[i]) - (p1f[i] - p0f[i]), 2);
    own += std::pow((p1s[i] - p0s[i]) - received[i], 2);
  }
  scale = std::sqrt(scale);
  lost = std::sqrt(lost);
  mismatch = std::sqrt(mismatch);
  own = std::sqrt(own);
  std::printf("spheres' momentum %.6e N s, impulse lost %.6e N s; plate's gain differs by %.3e (relative %.3e); "
              "the spheres' momentum change differs from the impulse they received by %.3e\n",
              scale, lost, mismatch, mismatch / scale, own);
  // The spheres must really have bounced, or the test proves nothing.
  EXPECT_GT(lost, 0.5 * scale);
  EXPECT_LT(mismatch / scale, kRelativeTolerance);
  EXPECT_LT(own / scale, kRelativeTolerance);
}

}  // namespace
}  // namespace awj::system_test
