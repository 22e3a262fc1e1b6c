// Patch test on a distorted mesh (Irons patch test; for the one-point hex see
// Flanagan & Belytschko 1981, IJNME 17:679): a linear velocity field v = G x0
// driven on the boundary nodes must give the same stress in every element.
// Reference stress: sigma = lambda tr(eps) I + 2 mu eps with the discrete
// logarithmic strain eps = sum_n dt_n G (I + t_{n+1/2} G)^-1, which is what
// the mid-step velocity gradient of v = G x0 integrates to for symmetric G
// (no spin). Tolerance 1e-9 relative (round-off); hourglass energy ~0.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "fem_solver/box_mesher.hpp"
#include "fem_solver/solver.hpp"

namespace awj::fem {
namespace {

TEST(PatchTest, DistortedMeshPatchTestGivesConstantStrain) {
  Config config;
  const double h = 1e-3;
  config.mesh.x = {0.0, 3 * h, 3};
  config.mesh.y = {0.0, 3 * h, 3};
  config.mesh.z = {0.0, 3 * h, 3};
  Mesh mesh = build_box_mesh(config.mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3 * h, 0.3 * h);
  std::vector<bool> boundary(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const int i = n % 4, j = (n / 4) % 4, k = n / 16;
    boundary[n] = i == 0 || i == 3 || j == 0 || j == 3 || k == 0 || k == 3;
    if (boundary[n]) continue;
    mesh.x[n] += jitter(rng);
    mesh.y[n] += jitter(rng);
    mesh.z[n] += jitter(rng);
  }
  Solver solver(config, mesh);

  Eigen::Matrix3d G;
  G << 100.0, 30.0, -20.0, 30.0, -50.0, 10.0, -20.0, 10.0, 80.0;  // symmetric, 1/s
  Nodes& nodes = solver.nodes_mutable();
  for (int n = 0; n < nodes.size(); ++n) {
    const Eigen::Vector3d v = G * Eigen::Vector3d(nodes.x0[n], nodes.y0[n], nodes.z0[n]);
    nodes.vx[n] = v.x();
    nodes.vy[n] = v.y();
    nodes.vz[n] = v.z();
    if (boundary[n]) solver.prescribe_velocity(n, v);
  }

  Eigen::Matrix3d strain = Eigen::Matrix3d::Zero();
  for (int s = 0; s < 30; ++s) {
    const double dt = solver.stable_dt();
    const double t_mid = solver.time() + 0.5 * dt;
    strain += dt * G * (Eigen::Matrix3d::Identity() + t_mid * G).inverse();
    solver.step(dt);
  }
  const ElasticMaterial m;
  const double lambda = m.young * m.poisson / ((1 + m.poisson) * (1 - 2 * m.poisson));
  const double mu = m.young / (2 * (1 + m.poisson));
  const Eigen::Matrix3d stress =
      lambda * strain.trace() * Eigen::Matrix3d::Identity() + 2 * mu * strain;
  const double scale = stress.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 1e6);

  const ElementState& e = solver.element_state();
  for (int k = 0; k < solver.num_elements(); ++k) {
    EXPECT_NEAR(e.sxx[k], stress(0, 0), 1e-9 * scale) << k;
    EXPECT_NEAR(e.syy[k], stress(1, 1), 1e-9 * scale) << k;
    EXPECT_NEAR(e.szz[k], stress(2, 2), 1e-9 * scale) << k;
    EXPECT_NEAR(e.sxy[k], stress(0, 1), 1e-9 * scale) << k;
    EXPECT_NEAR(e.syz[k], stress(1, 2), 1e-9 * scale) << k;
    EXPECT_NEAR(e.szx[k], stress(2, 0), 1e-9 * scale) << k;
  }
  EXPECT_GT(solver.internal_energy(), 0.0);
  EXPECT_LT(solver.hourglass_energy(), 1e-12 * solver.internal_energy());
}

}  // namespace
}  // namespace awj::fem
