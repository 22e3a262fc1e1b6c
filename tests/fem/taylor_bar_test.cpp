// cases/taylor_bar through the adapter (case -> Config -> Solver), fem_solver's
// library alone: a copper bar at 227 m/s onto a rigid wall (Wilkins & Guinan
// 1973; benchmark set-up of Simo 1992, CMAME 99:61). References for the final
// shape at 80 us: impact-face radius 7.12 mm (Simo 1992; 7.11 mm Zienkiewicz
// & Taylor; 7.22 mm converged Q1/P0 hexahedra, Foulk et al. 2021), length
// 21.45 mm (21.4 - 21.5 in those references). Tolerance 3 % on both, at the
// case's resolution (5 core, 5 ring, 25 axial cells in the quarter; the
// convergence table in docs/cases.md shows -0.9 % and +0.6 % there). The
// hourglass energy must stay under 10 % of the internal energy, and the bar
// must have come to rest (kinetic energy under 1 % of the initial), so that
// the shape is final.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fem_solver/adapter/config_from_case.hpp"
#include "fem_solver/solver.hpp"
#include "protocol/case_file.hpp"

namespace awj::fem {
namespace {

constexpr double kRadiusReference = 7.12e-3;     // Simo 1992
constexpr double kRadiusQ1P0Reference = 7.22e-3;  // converged Q1/P0 hexahedra, Foulk et al. 2021
constexpr double kLengthReference = 21.45e-3;     // Simo 1992; Zienkiewicz & Taylor
constexpr double kTolerance = 0.03;

// The case as written (one-point bricks) or with every element fully
// integrated (fem.full_integration: the mean-dilatation Q1/P0 brick).
void expect_taylor_shape(bool full_integration, double radius_reference) {
  const cases::Case c = protocol::load_case(std::string(AWJ_SOURCE_DIR) + "/cases/taylor_bar.textproto");
  ASSERT_EQ(c.fem().plastic().failure_strain(), 0.0);  // the copper does not fail: no erosion
  Config config = config_from_case(c.fem());
  config.full_integration = full_integration;
  Solver solver(config);
  const double kinetic0 = solver.kinetic_energy();
  const auto t0 = std::chrono::steady_clock::now();
  solver.advance_to(c.end_time());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const Nodes& n = solver.nodes();
  double radius = 0, length = 0;
  for (int k = 0; k < n.size(); ++k) {
    if (n.z0[k] == 0) radius = std::max(radius, std::hypot(n.x[k], n.y[k]));  // the impact face
    length = std::max(length, n.z[k]);
  }
  const double hourglass = solver.hourglass_energy(), internal = solver.internal_energy();
  std::printf("Taylor bar, %d hexahedra (%zu fully integrated), %lld steps, %.1f s: radius %.4f mm (%+.2f %%), "
              "length %.4f mm (%+.2f %%), hourglass / internal energy %.4f, kinetic / initial %.2e\n",
              solver.num_elements(), solver.fully_integrated_elements().size(), solver.steps(), seconds,
              radius * 1e3, 100 * (radius / radius_reference - 1), length * 1e3,
              100 * (length / kLengthReference - 1), hourglass / internal, solver.kinetic_energy() / kinetic0);
  EXPECT_NEAR(radius / radius_reference, 1.0, kTolerance);
  EXPECT_NEAR(length / kLengthReference, 1.0, kTolerance);
  EXPECT_LT(hourglass, 0.1 * internal);
  EXPECT_LT(solver.kinetic_energy(), 0.01 * kinetic0);
}

TEST(TaylorBar, FinalRadiusAndLengthMatchSimo1992) { expect_taylor_shape(false, kRadiusReference); }

TEST(TaylorBar, FullyIntegratedTheFinalShapeIsThatOfConvergedQ1P0Hexahedra) {
  expect_taylor_shape(true, kRadiusQ1P0Reference);
}

}  // namespace
}  // namespace awj::fem
