// The fully integrated brick (fem_solver/selective_reduced_hex.hpp): the
// trilinear shape functions at the 2 x 2 x 2 Gauss points reproduce linear
// fields and the volume exactly (isoparametric completeness; Hughes 2000,
// The Finite Element Method, Sec. 3.6); it passes the patch test on a
// distorted mesh (Irons); on a parallelepiped under a linear velocity field
// it is the one-point brick without hourglass forces; it resists the
// hourglass modes that the one-point brick does not see (Flanagan &
// Belytschko 1981, IJNME 17:679), storing their energy instead of
// dissipating it; and mixed with one-point bricks a free body keeps its
// momentum. Round-off tolerances 1e-12 (geometry, momentum) and 1e-9 (stress
// after 30 steps, as tests/fem/patch_test.cpp).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "fem_solver/box_mesher.hpp"
#include "fem_solver/selective_reduced_hex.hpp"
#include "fem_solver/solver.hpp"
#include "test_support.hpp"

namespace awj::fem {
namespace {

TEST(SelectiveReducedHex, GaussPointGradientsReproduceLinearFieldsAndTheVolume) {
  for (unsigned seed = 21; seed <= 25; ++seed) {
    const HexVectors p = test::distorted_hex(seed);
    HexPointGradients g;
    ASSERT_TRUE(hex_point_gradients(p, g));
    double volume = 0;
    for (int q = 0; q < kGaussPoints; ++q) {
      volume += g.det[q];
      // sum_a x_a,i dN_a/dx_j = delta_ij, and sum_a dN_a/dx_j = 0 (rigid translation).
      const double* grad[3] = {g.nx[q], g.ny[q], g.nz[q]};
      for (int j = 0; j < 3; ++j) {
        double sx = 0, sy = 0, sz = 0, s1 = 0;
        for (int a = 0; a < 8; ++a) {
          sx += p.x[a] * grad[j][a], sy += p.y[a] * grad[j][a], sz += p.z[a] * grad[j][a];
          s1 += grad[j][a];
        }
        EXPECT_NEAR(sx, j == 0 ? 1.0 : 0.0, 1e-12);
        EXPECT_NEAR(sy, j == 1 ? 1.0 : 0.0, 1e-12);
        EXPECT_NEAR(sz, j == 2 ? 1.0 : 0.0, 1e-12);
        EXPECT_NEAR(s1 * 1e-3, 0.0, 1e-12);  // gradients ~1/mm
      }
    }
    EXPECT_NEAR(volume, hex_volume(p), 1e-12 * hex_volume(p));
  }
}

// tests/fem/patch_test.cpp's distorted 3 x 3 x 3 patch, fully integrated.
TEST(SelectiveReducedHex, PassesThePatchTestOnADistortedMesh) {
  Config config;
  config.full_integration = true;
  const test::DistortedPatch patch = test::distorted_patch(config);
  Solver solver(config, patch.mesh);
  ASSERT_EQ(solver.fully_integrated_elements().size(), 27u);
  Eigen::Matrix3d G;
  G << 100.0, 30.0, -20.0, 30.0, -50.0, 10.0, -20.0, 10.0, 80.0;  // symmetric, 1/s
  const Eigen::Matrix3d stress = test::drive_linear_field(solver, patch.boundary, G, 30);
  test::expect_uniform_stress(solver, stress);
  EXPECT_GT(solver.internal_energy(), 0.0);
  EXPECT_EQ(solver.hourglass_energy(), 0.0);
}

// A 2 x 2 x 2 block sheared into a parallelepiped, every node held at
// v = G x0 (G not symmetric: stretch and spin), MAT_003 yielding within the
// run. Each element stays a parallelepiped with a uniform velocity gradient,
// and the fully integrated brick must follow the one-point brick (no
// hourglass control) element for element.
TEST(SelectiveReducedHex, OnAParallelepipedUnderALinearFieldItIsTheOnePointBrick) {
  auto run = [](bool full) {
    Config config;
    config.mesh.x = {0.0, 2e-3, 2};
    config.mesh.y = {0.0, 2e-3, 2};
    config.mesh.z = {0.0, 2e-3, 2};
    config.material.plastic.enabled = true;
    config.hourglass_coefficient = 0.0;
    config.full_integration = full;
    Mesh mesh = build_box_mesh(config.mesh);
    for (int n = 0; n < mesh.num_nodes(); ++n) {  // x' = A x, A = I + shear
      const double x = mesh.x[n], y = mesh.y[n], z = mesh.z[n];
      mesh.x[n] = x + 0.3 * y - 0.1 * z, mesh.y[n] = 0.2 * x + y + 0.15 * z, mesh.z[n] = -0.1 * x + 0.25 * y + z;
    }
    Solver solver(config, mesh);
    Eigen::Matrix3d G;
    G << 900.0, 400.0, -200.0, -100.0, -500.0, 300.0, 250.0, 100.0, -300.0;  // 1/s
    Nodes& nodes = solver.nodes_mutable();
    for (int n = 0; n < nodes.size(); ++n) {
      const Eigen::Vector3d v = G * Eigen::Vector3d(nodes.x0[n], nodes.y0[n], nodes.z0[n]);
      nodes.vx[n] = v.x(), nodes.vy[n] = v.y(), nodes.vz[n] = v.z();
      solver.prescribe_velocity(n, v);
    }
    for (int s = 0; s < 40; ++s) solver.step(solver.stable_dt());
    return solver;
  };
  const Solver one = run(false), full = run(true);
  ASSERT_EQ(full.fully_integrated_elements().size(), 8u);
  const ElementState &a = one.element_state(), &b = full.element_state();
  double stress_scale = 0, strain = 0;
  for (int e = 0; e < one.num_elements(); ++e) {
    stress_scale = std::max({stress_scale, std::abs(a.sxx[e]), std::abs(a.sxy[e])});
    strain = std::max(strain, a.plastic_strain[e]);
  }
  ASSERT_GT(strain, 0.0) << "the block must yield";
  for (int e = 0; e < one.num_elements(); ++e) {
    EXPECT_NEAR(b.sxx[e], a.sxx[e], 1e-9 * stress_scale) << e;
    EXPECT_NEAR(b.syy[e], a.syy[e], 1e-9 * stress_scale) << e;
    EXPECT_NEAR(b.szz[e], a.szz[e], 1e-9 * stress_scale) << e;
    EXPECT_NEAR(b.sxy[e], a.sxy[e], 1e-9 * stress_scale) << e;
    EXPECT_NEAR(b.syz[e], a.syz[e], 1e-9 * stress_scale) << e;
    EXPECT_NEAR(b.szx[e], a.szx[e], 1e-9 * stress_scale) << e;
    EXPECT_NEAR(b.plastic_strain[e], a.plastic_strain[e], 1e-9 * strain) << e;
  }
  EXPECT_NEAR(full.internal_energy(), one.internal_energy(), 1e-9 * one.internal_energy());
}

// One free element moving in the first hourglass mode, v_x = v0 Gamma_0(a).
// The one-point brick without hourglass control feels nothing: the mode
// keeps its kinetic energy and no strain energy appears. The fully integrated
// brick resists it: within the first half period (the mode's frequency is
// omega = 1.76 c_s / L for a cube, a half period 6.5 steps here) most of its kinetic energy
// turns into strain energy, and over 400 steps the total stays bounded with
// no hourglass energy (elastic: nothing is dissipated).
// Step: a single free cube is stable below 0.747 L / c_p for either
// formulation (its largest eigenvalue with lumped mass; in a mesh the bound
// is 0.98 L / c_p, and 0.979 fully integrated), so the run takes 0.5.
// Tolerance on the total: 10 %, above the central-difference energy error
// (omega dt)^2 / 4 = 6 % at omega dt = 0.48.
TEST(SelectiveReducedHex, ResistsTheHourglassModesTheOnePointBrickDoesNotSee) {
  struct Run {
    double ke0 = 0, ke_min = 0, worst_total = 0, internal = 0, hourglass = 0;
  };
  auto run = [](bool full) {
    Config config;
    config.mesh.x = {0.0, 1e-3, 1};
    config.mesh.y = {0.0, 1e-3, 1};
    config.mesh.z = {0.0, 1e-3, 1};
    config.hourglass_coefficient = 0.0;
    config.time_step_scale = 0.5;
    config.full_integration = full;
    Solver solver(config);
    Nodes& nodes = solver.nodes_mutable();
    // Gamma_0 = xi eta, from the node positions (the box mesher's node
    // numbering is not the corner order of kHourglassBase).
    for (int n = 0; n < nodes.size(); ++n) {
      const double xi = nodes.x0[n] > 0.5e-3 ? 1 : -1, eta = nodes.y0[n] > 0.5e-3 ? 1 : -1;
      nodes.vx[n] = 1.0 * xi * eta;
    }
    Run r;
    r.ke0 = r.ke_min = solver.kinetic_energy();
    for (int s = 0; s < 400; ++s) {
      solver.step(solver.stable_dt());
      if (s < 7) r.ke_min = std::min(r.ke_min, solver.kinetic_energy());
      const double total = solver.kinetic_energy() + solver.internal_energy();
      r.worst_total = std::max(r.worst_total, std::abs(total / r.ke0 - 1));
    }
    r.internal = solver.internal_energy();
    r.hourglass = solver.hourglass_energy();
    return r;
  };
  const Run one = run(false);
  EXPECT_EQ(one.ke_min, one.ke0);
  EXPECT_LT(one.worst_total, 1e-12);
  EXPECT_LT(std::abs(one.internal), 1e-12 * one.ke0);

  const Run full = run(true);
  EXPECT_LT(full.ke_min, 0.2 * full.ke0);
  EXPECT_LT(full.worst_total, 0.10);
  EXPECT_EQ(full.hourglass, 0.0);
}

// Full integration in a region: the elements whose centre lies in it, and a
// free body of both kinds keeps its momentum to round-off.
TEST(SelectiveReducedHex, InARegionOnlyItsElementsAndAMixedFreeBodyKeepsItsMomentum) {
  Config config;
  config.mesh.x = {0.0, 2e-3, 6, true, 0.5e-3, 3.0};
  config.mesh.y = {-1e-3, 1e-3, 5, true, 0.0, 2.0};
  config.mesh.z = {0.0, 1e-3, 4, true, 1e-3, 2.5};
  config.full_integration = true;
  Box half;
  half.lo = Eigen::Vector3d(-1, -1, -1);
  half.hi = Eigen::Vector3d(0.5e-3, 1, 1);
  config.full_integration_regions.push_back(half);
  Solver solver(config);
  int expected = 0;
  for (int e = 0; e < solver.num_elements(); ++e) {
    double cx = 0;
    for (int n : solver.elements()[e]) cx += solver.nodes().x0[n] / 8;
    expected += cx <= 0.5e-3;
  }
  ASSERT_GT(expected, 0);
  ASSERT_LT(expected, solver.num_elements());
  EXPECT_EQ(static_cast<int>(solver.fully_integrated_elements().size()), expected);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  Nodes& n = solver.nodes_mutable();
  double scale = 0;
  for (int k = 0; k < n.size(); ++k) {
    n.vx[k] = speed(rng), n.vy[k] = speed(rng), n.vz[k] = speed(rng);
    scale += n.mass[k] * std::sqrt(n.vx[k] * n.vx[k] + n.vy[k] * n.vy[k] + n.vz[k] * n.vz[k]);
  }
  const Eigen::Vector3d p0 = solver.momentum();
  for (int s = 0; s < 200; ++s) solver.step(solver.stable_dt());
  EXPECT_LT((solver.momentum() - p0).norm() / scale, 1e-12);
  EXPECT_GT(solver.internal_energy(), 0.0);
  EXPECT_GT(solver.hourglass_energy(), 0.0);  // the one-point half still has its control
}

// An element with a positive volume but a folded corner (det J < 0 at a
// Gauss point) cannot be integrated at its points: refused, by index.
TEST(SelectiveReducedHex, AFoldedElementIsRefusedByIndex) {
  Config config;
  config.mesh.x = {0.0, 1e-3, 1};
  config.mesh.y = {0.0, 1e-3, 1};
  config.mesh.z = {0.0, 1e-3, 1};
  Mesh mesh = build_box_mesh(config.mesh);
  int far = 0;  // the node at (1, 1, 1) mm, pulled in past the centre
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (mesh.x[n] > 0.5e-3 && mesh.y[n] > 0.5e-3 && mesh.z[n] > 0.5e-3) far = n;
  mesh.x[far] = mesh.y[far] = mesh.z[far] = 0.3e-3;
  ASSERT_NO_THROW(Solver(config, mesh)) << "the one-point brick takes it (positive volume)";
  config.full_integration = true;
  try {
    Solver solver(config, mesh);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.elements[0] has a non-positive Jacobian at a Gauss point"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace awj::fem
