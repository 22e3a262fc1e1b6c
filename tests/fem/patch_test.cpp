// Patch test on a distorted mesh (Irons patch test; for the one-point hex see
// Flanagan & Belytschko 1981, IJNME 17:679): a linear velocity field v = G x0
// driven on the boundary nodes must give the same stress in every element.
// Reference stress: sigma = lambda tr(eps) I + 2 mu eps with the discrete
// logarithmic strain eps = sum_n dt_n G (I + t_{n+1/2} G)^-1, which is what
// the mid-step velocity gradient of v = G x0 integrates to for symmetric G
// (no spin). Tolerance 1e-9 relative (round-off); hourglass energy ~0.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "fem_solver/solver.hpp"
#include "test_support.hpp"

namespace awj::fem {
namespace {

TEST(PatchTest, DistortedMeshPatchTestGivesConstantStrain) {
  Config config;
  const test::DistortedPatch patch = test::distorted_patch(config);
  Solver solver(config, patch.mesh);
  Eigen::Matrix3d G;
  G << 100.0, 30.0, -20.0, 30.0, -50.0, 10.0, -20.0, 10.0, 80.0;  // symmetric, 1/s
  const Eigen::Matrix3d stress = test::drive_linear_field(solver, patch.boundary, G, 30);
  test::expect_uniform_stress(solver, stress);
  EXPECT_GT(solver.internal_energy(), 0.0);
  EXPECT_LT(solver.hourglass_energy(), 1e-12 * solver.internal_energy());
}

}  // namespace
}  // namespace awj::fem
