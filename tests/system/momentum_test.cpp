// With no fixed nodes and no walls, the total momentum of particles plus nodes
// is conserved over a coupled run (cases/free_jet_momentum).
// Reference: Newton's third law holds pairwise in SPH, in the element forces
// and in the contact (particle force = - sum of node reactions), and both
// solvers hold each contact force over the same window. Tolerance 1e-9
// relative (the bound; round-off is far below it).
#include <gtest/gtest.h>

#include <cmath>

#include "run_support.hpp"

namespace awj::system_test {
namespace {

constexpr double kRelativeTolerance = 1e-9;

TEST(CoupledMomentum, TotalMomentumOfParticlesAndNodesIsConserved) {
  const std::string out = fresh_out_dir("free_jet_momentum");
  const Result r = run_coupled(source_path("cases/free_jet_momentum.textproto"), out, 25102);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto p0s = json_numbers(out + "/sph_solver_summary.json", "momentum_initial");
  const auto p1s = json_numbers(out + "/sph_solver_summary.json", "momentum_final");
  const auto p0f = json_numbers(out + "/fem_solver_summary.json", "momentum_initial");
  // The coupler gathers what each participant's Goodbye said into its folder.
  for (const char* name : {"sph_solver", "fem_solver"})
    EXPECT_EQ(read_text(out + "/participants/" + name + "_summary.json"),
              read_text(out + "/" + name + "_summary.json"))
        << name;
  const auto p1f = json_numbers(out + "/fem_solver_summary.json", "momentum_final");
  ASSERT_EQ(p0s.size(), 3u);
  double total0 = 0, change = 0, exchanged = 0;
  for (int i = 0; i < 3; ++i) {
    total0 += (p0s[i] + p0f[i]) * (p0s[i] + p0f[i]);
    change += std::pow(p1s[i] + p1f[i] - p0s[i] - p0f[i], 2);
    exchanged += std::pow(p1f[i] - p0f[i], 2);
  }
  total0 = std::sqrt(total0);
  change = std::sqrt(change);
  exchanged = std::sqrt(exchanged);
  std::printf("momentum: initial %.6e, transferred to the plate %.6e, total change %.3e (relative %.3e)\n", total0,
              exchanged, change, change / total0);
  // The jet must really have hit the plate, or the test proves nothing.
  EXPECT_GT(exchanged, 0.1 * total0);
  EXPECT_LT(change / total0, kRelativeTolerance);
}

}  // namespace
}  // namespace awj::system_test
