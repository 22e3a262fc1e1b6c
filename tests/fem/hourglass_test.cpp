// Flanagan-Belytschko viscous hourglass control. Reference: Flanagan &
// Belytschko 1981, IJNME 17:679 -- the hourglass shape vectors gamma are
// orthogonal to linear velocity fields and sum to zero over the corners, so
// the forces are self-equilibrated and vanish for rigid motion.
// Tolerance: round-off (1e-12 of the force scale).

#include "fem_solver/hourglass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_support.hpp"

namespace awj::fem {
namespace {

struct HourglassResult {
  double force[8][3] = {};
  double power = 0;
};

HourglassResult hourglass_of(const HexVectors& p, const HexVectors& v, double kappa) {
  HexGradient g;
  const double volume = hex_volume_gradient(p, g);
  HourglassResult r;
  r.power = add_hourglass_forces(p, v, g, volume, kappa, r.force);
  return r;
}

TEST(Hourglass, HourglassForcesSumToZeroAndVanishForRigidMotion) {
  const double kappa = 3.7;
  for (unsigned seed = 11; seed <= 15; ++seed) {
    const HexVectors p = test::distorted_hex(seed);

    // Arbitrary velocities: self-equilibrated forces, non-negative dissipation.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> speed(-10.0, 10.0);
    HexVectors v;
    for (int a = 0; a < 8; ++a) v.x[a] = speed(rng), v.y[a] = speed(rng), v.z[a] = speed(rng);
    const HourglassResult random = hourglass_of(p, v, kappa);
    double largest = 0, sum[3] = {0, 0, 0};
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i) {
        sum[i] += random.force[a][i];
        largest = std::max(largest, std::abs(random.force[a][i]));
      }
    ASSERT_GT(largest, 0.0);
    for (double s : sum) EXPECT_NEAR(s, 0.0, 1e-12 * largest);
    EXPECT_GT(random.power, 0.0);

    // Rigid motion v = v0 + omega x x: no hourglass force.
    const double v0[3] = {4.0, -7.0, 2.5}, omega[3] = {3e3, -1e3, 2e3};
    HexVectors rigid;
    for (int a = 0; a < 8; ++a) {
      rigid.x[a] = v0[0] + omega[1] * p.z[a] - omega[2] * p.y[a];
      rigid.y[a] = v0[1] + omega[2] * p.x[a] - omega[0] * p.z[a];
      rigid.z[a] = v0[2] + omega[0] * p.y[a] - omega[1] * p.x[a];
    }
    const HourglassResult still = hourglass_of(p, rigid, kappa);
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(still.force[a][i], 0.0, 1e-12 * kappa * 10.0);
    EXPECT_NEAR(still.power, 0.0, 1e-20 * kappa * 100.0);
  }
}

TEST(Hourglass, ViscosityFollowsLsDynaType1Scaling) {
  // kappa = Q rho c V^(2/3) / 4
  EXPECT_NEAR(hourglass_viscosity(0.1, 8000.0, 6000.0, 1e-9), 0.1 * 8000 * 6000 * 1e-6 / 4, 1e-12);
}

}  // namespace
}  // namespace awj::fem
