// *MAT_PLASTIC_KINEMATIC (LS-DYNA MAT_003; LS-DYNA Theory Manual, material 3;
// Krieg & Key 1976): radial return with combined hardening.
//
// The direct update-function tests drive plastic_kinematic_return (after
// jaumann_update, no spin) with constant strain-rate steps. Without spin the
// elastic update is additive (sigma += C : D dt), and the radial return is
// exact for linear hardening under proportional loading (Krieg & Key 1976;
// Simo & Hughes 1998, Computational Inelasticity, Sec. 3.3), so the results
// equal the analytic curves up to round-off: tolerance 1e-9 relative to the
// yield stress (round-off of a few hundred updates is ~1e-13).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fem_solver/elastic_material.hpp"
#include "fem_solver/plastic_kinematic.hpp"
#include "fem_solver/solver.hpp"
#include "test_support.hpp"

namespace awj::fem {
namespace {

constexpr double kRelTol = 1e-9;

struct Point {
  Stress stress{0, 0, 0, 0, 0, 0};
  PlasticHistory history;
};

// One uniaxial-stress step: axial rate `rate` over dt, lateral rate (yy = zz)
// iterated by secant until sigma_yy = sigma_zz = 0 (the lateral response is
// piecewise linear in the lateral rate, so the secant converges in a few steps).
void uniaxial_stress_step(const ElasticMaterial& m, double rate, double dt, Point& point) {
  const LameConstants lame = lame_constants(m);
  const double ep = plastic_hardening_modulus(m.plastic, m.young);
  auto trial = [&](double lateral, Point& out) {
    out = point;
    const double L[3][3] = {{rate, 0, 0}, {0, lateral, 0}, {0, 0, lateral}};
    jaumann_update(lame, L, dt, out.stress);
    plastic_kinematic_return(m.plastic, lame.mu, ep, L, dt, out.stress, out.history);
    return out.stress.yy;
  };
  Point out;
  double d0 = -m.poisson * rate, d1 = -0.5 * rate;
  double f0 = trial(d0, out), f1 = trial(d1, out);
  for (int it = 0; it < 60 && f1 != 0 && f1 != f0; ++it) {
    const double d2 = d1 - f1 * (d1 - d0) / (f1 - f0);
    d0 = d1;
    f0 = f1;
    d1 = d2;
    f1 = trial(d1, out);
    if (std::abs(f1) < 1e-14 * m.plastic.yield_stress) break;
  }
  trial(d1, out);
  ASSERT_LT(std::abs(out.stress.yy), 1e-12 * m.plastic.yield_stress);
  point = out;
}

ElasticMaterial plastic_steel(double tangent, double beta) {
  ElasticMaterial m;
  m.plastic.enabled = true;
  m.plastic.tangent_modulus = tangent;
  m.plastic.beta = beta;
  return m;
}

// Reference: bilinear uniaxial curve sigma = E eps (eps <= sigma_0 / E),
// sigma = sigma_0 + E_tan (eps - sigma_0 / E) beyond; plastic strain
// eps - sigma / E. Any beta (monotonic loading). Tolerance kRelTol * sigma_0.
TEST(PlasticKinematic, OneElementUniaxialTensionFollowsTheBilinearCurve) {
  for (double beta : {0.0, 0.5, 1.0}) {
    const ElasticMaterial m = plastic_steel(273e6, beta);  // AISI 1018 defaults
    const double E = m.young, s0 = m.plastic.yield_stress, et = m.plastic.tangent_modulus;
    Point point;
    const double dt = 1e-6, rate = 50.0;  // strain increment 5e-5 per step
    double strain = 0;
    bool yielded = false;
    for (int n = 0; n < 400; ++n) {
      uniaxial_stress_step(m, rate, dt, point);
      strain += rate * dt;
      const double expected = strain <= s0 / E ? E * strain : s0 + et * (strain - s0 / E);
      yielded = yielded || strain > s0 / E;
      EXPECT_NEAR(point.stress.xx, expected, kRelTol * s0) << "beta " << beta << " step " << n;
      EXPECT_NEAR(point.history.plastic_strain, std::max(0.0, strain - expected / E), kRelTol)
          << "beta " << beta << " step " << n;
    }
    EXPECT_TRUE(yielded);
    EXPECT_GT(point.stress.xx, s0 + et * 0.015);
  }
}

// Reference (e.g. Lubliner, Plasticity Theory, Sec. 3.3; Krieg & Key 1976):
// after tension to sigma_max, reverse yield occurs at sigma_max - 2 sigma_0
// for kinematic hardening (beta = 0, Bauschinger) and at -sigma_max for
// isotropic hardening (beta = 1). The reverse yield stress sigma_r is
// recovered exactly from the end point of the reverse plastic branch,
// sigma_end = sigma_r + E_tan (eps_end - eps_r), eps_r = eps_max + (sigma_r -
// sigma_max) / E, and checked to kRelTol * sigma_0; the plastic strain must
// stay constant while the reverse stress is above sigma_r.
TEST(PlasticKinematic, ReversalShowsBauschingerAtBetaZeroAndIsotropicAtBetaOne) {
  for (double beta : {0.0, 1.0}) {
    const ElasticMaterial m = plastic_steel(10e9, beta);  // stiff hardening: clear contrast
    const double E = m.young, s0 = m.plastic.yield_stress, et = m.plastic.tangent_modulus;
    Point point;
    const double dt = 1e-6, rate = 50.0;
    double strain = 0;
    for (int n = 0; n < 400; ++n) {
      uniaxial_stress_step(m, rate, dt, point);
      strain += rate * dt;
    }
    const double strain_max = strain, sigma_max = point.stress.xx;
    const double eps_p_max = point.history.plastic_strain;
    const double expected = beta == 0.0 ? sigma_max - 2 * s0 : -sigma_max;
    ASSERT_GT(sigma_max, s0 * 1.5);
    for (int n = 0; n < 300; ++n) {
      uniaxial_stress_step(m, -rate, dt, point);
      strain -= rate * dt;
      if (point.stress.xx > expected + 1e-6 * s0) {
        EXPECT_EQ(point.history.plastic_strain, eps_p_max) << "beta " << beta << " step " << n;
      }
    }
    ASSERT_LT(point.stress.xx, expected);  // well into the reverse plastic branch
    EXPECT_GT(point.history.plastic_strain, eps_p_max);
    const double sigma_r =
        (point.stress.xx - et * (strain - strain_max) - et * sigma_max / E) / (1.0 - et / E);
    EXPECT_NEAR(sigma_r, expected, kRelTol * s0) << "beta " << beta;
  }
}

// Golden scenario: 2x2x2 block, bottom fixed, a non-uniform initial velocity
// with shear and spin, 40 steps (Jaumann rotation and hourglass exercised).
Solver golden_scenario_solver(const Config& base) {
  Config config = base;
  config.mesh.x = {0.0, 2e-3, 2};
  config.mesh.y = {0.0, 2e-3, 2};
  config.mesh.z = {0.0, 2e-3, 2};
  FixedNodes bottom;
  bottom.region.lo = Eigen::Vector3d(-1, -1, -1);
  bottom.region.hi = Eigen::Vector3d(1, 1, 0);
  bottom.x = bottom.y = bottom.z = true;
  config.fixed.push_back(bottom);
  Solver solver(config);
  Nodes& n = solver.nodes_mutable();
  for (int k = 0; k < n.size(); ++k) {
    if (n.z0[k] <= 0) continue;
    const double x = n.x0[k] * 1e3, y = n.y0[k] * 1e3, z = n.z0[k] * 1e3;
    n.vx[k] = 3.0 * z + 1.1 * y * z - 0.7 * x;
    n.vy[k] = -2.0 * z + 0.4 * x * y + 0.9 * x * z;
    n.vz[k] = -5.0 * z + 0.3 * x - 0.6 * y * x;
  }
  for (int s = 0; s < 40; ++s) solver.step(solver.stable_dt());
  return solver;
}

// Reference: stresses of elements 0, 3, 7 printed (%.17g) by the purely
// elastic library before MAT_PLASTIC_KINEMATIC was added. Plastic disabled
// must reproduce them (EXPECT_DOUBLE_EQ, 4 ulp: same arithmetic). Plastic
// enabled with an unreachable yield stress must give bit-identical stresses
// and zero plastic work (the return is skipped when f <= 0).
TEST(PlasticKinematic, ElasticOnlyMaterialIsUnchanged) {
  const double golden[3][6] = {
      {-50498906.044807278, -43515599.990989916, -81694308.664712697, -120861.65632649319,
       12286557.067684643, -7843462.7436650917},
      {-20403519.517909598, -26991664.84605176, -93536850.514689907, 86007.522516580066,
       742617.40079657175, -18651880.931709111},
      {60903083.651479892, 70223117.585421592, 19284319.935045943, -1445785.4271430855,
       -7631744.7363763507, 9312614.7686396781}};
  const Solver elastic = golden_scenario_solver(Config{});
  Config unreachable;
  unreachable.material.plastic.enabled = true;
  unreachable.material.plastic.yield_stress = 1e15;
  const Solver plastic = golden_scenario_solver(unreachable);
  const ElementState& a = elastic.element_state();
  const ElementState& b = plastic.element_state();
  const int elements[3] = {0, 3, 7};
  for (int i = 0; i < 3; ++i) {
    const int k = elements[i];
    const double s[6] = {a.sxx[k], a.syy[k], a.szz[k], a.sxy[k], a.syz[k], a.szx[k]};
    for (int c = 0; c < 6; ++c) EXPECT_DOUBLE_EQ(s[c], golden[i][c]) << k << " " << c;
  }
  for (int k = 0; k < elastic.num_elements(); ++k) {
    EXPECT_EQ(a.sxx[k], b.sxx[k]);
    EXPECT_EQ(a.syy[k], b.syy[k]);
    EXPECT_EQ(a.szz[k], b.szz[k]);
    EXPECT_EQ(a.sxy[k], b.sxy[k]);
    EXPECT_EQ(a.syz[k], b.syz[k]);
    EXPECT_EQ(a.szx[k], b.szx[k]);
    EXPECT_EQ(b.plastic_strain[k], 0.0);
  }
  EXPECT_EQ(elastic.plastic_work(), 0.0);
  EXPECT_EQ(plastic.plastic_work(), 0.0);
}

// Through the Solver: one hexahedron, all nodes driven with v = (g x0, 0, 0)
// (uniaxial strain, no dynamics, no hourglass). With the discrete logarithmic
// strain eps = sum dt g / (1 + g t_mid) (see patch_test.cpp), J2 with linear
// hardening gives in monotonic loading, for any beta:
// Delta = sigma_xx - sigma_yy = 2 G eps (elastic), eps_p = (2 G eps - sigma_0) /
// (3 G + E_p) and Delta = 2 G eps - 3 G eps_p (plastic); plastic work per step
// V_mid Delta_new d eps_p with V_mid = V0 (1 + g t_mid). Tolerance kRelTol.
// The sum also matches the continuous V0 (sigma_0 eps_p + E_p eps_p^2 / 2) to
// within the volume change eps (1 %) plus E_p d eps_p / (2 sigma_0): 2 %.
TEST(PlasticKinematic, SolverUniaxialStrainGivesAnalyticPlasticStrainAndWork) {
  Config config;
  const double h = 1e-3, g = 200.0;
  config.mesh.x = config.mesh.y = config.mesh.z = {0.0, h, 1};
  config.material.plastic.enabled = true;
  config.material.plastic.beta = 0.3;
  config.material.plastic.tangent_modulus = 5e9;
  Solver solver(config);
  Nodes& nodes = solver.nodes_mutable();
  for (int n = 0; n < nodes.size(); ++n) {
    const Eigen::Vector3d v(g * nodes.x0[n], 0, 0);
    nodes.vx[n] = v.x();
    solver.prescribe_velocity(n, v);
  }
  const ElasticMaterial& m = config.material;
  const double G = lame_constants(m).mu, s0 = m.plastic.yield_stress;
  const double ep = plastic_hardening_modulus(m.plastic, m.young);
  const double v0 = h * h * h;
  double strain = 0, eps_p = 0, work = 0;
  while (strain < 0.01) {
    const double dt = solver.stable_dt();
    const double t_mid = solver.time() + 0.5 * dt;
    strain += dt * g / (1 + g * t_mid);
    solver.step(dt);
    const double eps_p_new = std::max(0.0, (2 * G * strain - s0) / (3 * G + ep));
    const double delta = 2 * G * strain - 3 * G * eps_p_new;
    work += v0 * (1 + g * t_mid) * delta * (eps_p_new - eps_p);
    eps_p = eps_p_new;
    const ElementState& e = solver.element_state();
    ASSERT_NEAR(e.sxx[0] - e.syy[0], delta, kRelTol * s0);
    ASSERT_NEAR(e.plastic_strain[0], eps_p, kRelTol);
  }
  ASSERT_GT(eps_p, 0.005);
  EXPECT_NEAR(solver.plastic_work(), work, kRelTol * work);
  const double continuous = v0 * (s0 * eps_p + 0.5 * ep * eps_p * eps_p);
  EXPECT_NEAR(solver.plastic_work(), continuous, 0.02 * continuous);
  EXPECT_LT(solver.plastic_work(), solver.internal_energy());
}

// Reference: Cowper-Symonds, sigma_y = sigma_0 (1 + (eps_dot / C)^(1/p))
// (Jones 1989, Structural Impact, Ch. 8; mild steel C = 40.4 1/s, p = 5).
// Isochoric extension D = diag(r, -r/2, -r/2) has effective rate
// sqrt(2/3 D':D') = r exactly; with E_tan = 0 the effective stress
// sqrt(3/2 s:s) = |sigma_xx - sigma_yy| after yield equals sigma_y.
// Tolerance kRelTol.
TEST(PlasticKinematic, CowperSymondsScalesTheYieldStress) {
  for (bool rate_on : {false, true}) {
    ElasticMaterial m = plastic_steel(0.0, 0.0);
    if (rate_on) {
      m.plastic.cs_c = 40.4;
      m.plastic.cs_p = 5;
    }
    const LameConstants lame = lame_constants(m);
    const double r = 1000.0, dt = 1e-7;
    const double L[3][3] = {{r, 0, 0}, {0, -0.5 * r, 0}, {0, 0, -0.5 * r}};
    Point point;
    for (int n = 0; n < 100; ++n) {  // total strain 0.01, yield at ~0.0011 (static)
      jaumann_update(lame, L, dt, point.stress);
      plastic_kinematic_return(m.plastic, lame.mu, 0.0, L, dt, point.stress, point.history);
    }
    const double expected =
        m.plastic.yield_stress * (rate_on ? 1.0 + std::pow(r / 40.4, 1.0 / 5.0) : 1.0);
    EXPECT_GT(point.history.plastic_strain, 0.0);
    EXPECT_NEAR(point.stress.xx - point.stress.yy, expected, kRelTol * expected) << rate_on;
  }
}

using test::rejection;

TEST(PlasticKinematic, BadValuesOfEachNewFieldAreRefusedNamingTheField) {
  struct Case {
    const char* field;
    void (*set)(PlasticKinematic&);
  };
  const Case cases[] = {
      {"material.plastic.yield_stress", [](PlasticKinematic& p) { p.yield_stress = 0; }},
      {"material.plastic.yield_stress", [](PlasticKinematic& p) { p.yield_stress = -1e6; }},
      {"material.plastic.tangent_modulus", [](PlasticKinematic& p) { p.tangent_modulus = -1; }},
      {"material.plastic.tangent_modulus", [](PlasticKinematic& p) { p.tangent_modulus = 210e9; }},
      {"material.plastic.beta", [](PlasticKinematic& p) { p.beta = -0.1; }},
      {"material.plastic.beta", [](PlasticKinematic& p) { p.beta = 1.5; }},
      {"material.plastic.cs_c", [](PlasticKinematic& p) { p.cs_c = -1; }},
      {"material.plastic.cs_p", [](PlasticKinematic& p) { p.cs_p = -1; }},
      {"material.plastic.cs_p", [](PlasticKinematic& p) { p.cs_c = 40.4; }},
      {"material.plastic.cs_c", [](PlasticKinematic& p) { p.cs_p = 5; }},
  };
  for (const Case& c : cases) {
    for (bool enabled : {false, true}) {
      Config config;
      config.material.plastic.enabled = enabled;
      c.set(config.material.plastic);
      const std::string message = rejection(config);
      EXPECT_NE(message.find(c.field), std::string::npos) << c.field << ": " << message;
      EXPECT_NE(message.find("got"), std::string::npos) << message;
    }
  }
  Config good;
  good.material.plastic.enabled = true;
  good.material.plastic.cs_c = 40.4;
  good.material.plastic.cs_p = 5;
  good.material.plastic.beta = 1;
  EXPECT_EQ(rejection(good), "accepted");
}

}  // namespace
}  // namespace awj::fem
