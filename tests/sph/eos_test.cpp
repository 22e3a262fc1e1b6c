// Mie-Gruneisen equation of state against the shock Hugoniot it is built on.

#include <gtest/gtest.h>

#include <cmath>

#include "sph_solver/eos.hpp"

namespace awj::sph {
namespace {

// Shock speed of the Steinberg Us-up relation (Steinberg 1996, UCRL-MA-106439):
//   Us = C + S1 up + S2 up (up/Us) + S3 up (up/Us)^2,
// solved by fixed-point iteration (a contraction here: |d/dUs| ~ 0.1).
double shock_speed(const MieGruneisenParams& m, double up) {
  double us = m.c0 + m.s1 * up;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double eta = up / us;
    const double next = m.c0 + m.s1 * up + m.s2 * up * eta + m.s3 * up * eta * eta;
    const bool converged = std::abs(next - us) <= 1e-14 * us;
    us = next;
    if (converged) return us;
  }
  ADD_FAILURE() << "Us-up fixed point did not converge for up = " << up;
  return us;
}

// On the Hugoniot from rest the EOS must give the Rankine-Hugoniot pressure:
// mass rho/rho0 = Us/(Us - up) -> mu = up/(Us - up); momentum p = rho0 Us up;
// energy jump e = up^2/2 -> E = rho0 up^2/2. The EOS is algebraically p_H +
// Gamma rho (e - e_H), so the match is exact up to round-off: 1e-12 relative.
TEST(MieGruneisenEos, MieGruneisenCompressedBranchReproducesHugoniotToRoundOff) {
  const MieGruneisenParams water;  // Wang et al. 2010, Table 2
  const MieGruneisenEos eos(water);
  for (double up = 10.0; up <= 1000.0; up += 10.0) {
    const double us = shock_speed(water, up);
    const double mu = up / (us - up);
    const double rho = water.rho0 * (1.0 + mu);
    const double e = 0.5 * up * up;  // E / rho0
    const double expected = water.rho0 * us * up;
    EXPECT_NEAR(eos.raw_pressure(rho, e), expected, 1e-12 * expected) << "up = " << up;
  }
  // Published check value, Wang et al. 2010: up = 447.2 m/s -> Us = 2467.2 m/s,
  // p = 1.1033 GPa; compared at the printed precision, 1e-4 relative.
  const double up = 447.2;
  const double us = shock_speed(water, up);
  EXPECT_NEAR(us, 2467.2, 1e-4 * 2467.2);
  const double rho = water.rho0 * us / (us - up);
  EXPECT_NEAR(eos.raw_pressure(rho, 0.5 * up * up), 1.1033e9, 1e-4 * 1.1033e9);
}

// c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho with the analytic derivatives,
// against central differences of raw_pressure. Steps 1e-6 relative: the
// truncation error (~1e-12 relative) and the cancellation error
// (~1e-16 p / (1e-6 rho c^2) < 1e-10) are both far below the 1e-7 tolerance.
TEST(MieGruneisenEos, MieGruneisenSoundSpeedMatchesFiniteDifference) {
  const MieGruneisenParams water;
  const MieGruneisenEos eos(water);
  for (double mu : {-0.05, -0.01, -1e-4, 1e-4, 0.01, 0.1, 0.3}) {
    for (double e : {0.0, 1e4, 1e5}) {
      const double rho = water.rho0 * (1.0 + mu);
      const double d_rho = 1e-6 * rho;
      const double d_e = 1e-6 * (e + 1e4);
      const double dp_drho = (eos.raw_pressure(rho + d_rho, e) - eos.raw_pressure(rho - d_rho, e)) / (2.0 * d_rho);
      const double dp_de = (eos.raw_pressure(rho, e + d_e) - eos.raw_pressure(rho, e - d_e)) / (2.0 * d_e);
      EXPECT_NEAR(eos.dp_drho_at_constant_e(rho, e), dp_drho, 1e-7 * std::abs(dp_drho)) << "mu " << mu << " e " << e;
      EXPECT_NEAR(eos.dp_de_at_constant_rho(rho), dp_de, 1e-7 * std::abs(dp_de)) << "mu " << mu << " e " << e;
      const double p = eos.raw_pressure(rho, e);
      const double c2_numeric = dp_drho + p / (rho * rho) * dp_de;
      EXPECT_NEAR(eos.raw_sound_speed_squared(rho, e), c2_numeric, 1e-7 * c2_numeric) << "mu " << mu << " e " << e;
      // No floor or cutoff is active in these states: evaluate() agrees.
      EXPECT_DOUBLE_EQ(eos.sound_speed(rho, e), std::sqrt(eos.raw_sound_speed_squared(rho, e)));
    }
  }
}

TEST(MieGruneisenEos, SoundSpeedIsFlooredAndPressureCutAfterwards) {
  const MieGruneisenParams water;
  const double cutoff = -1e6;
  const MieGruneisenEos eos(water, cutoff);
  // Strong tension with a large energy: c^2 of the formula is below the floor.
  const double rho = 0.5 * water.rho0;
  const double e = -2e6;
  ASSERT_LT(eos.raw_sound_speed_squared(rho, e), std::pow(eos.min_sound_speed(), 2));
  const MieGruneisenEos::State state = eos.evaluate(rho, e);
  EXPECT_EQ(state.sound_speed, 0.05 * water.c0);
  EXPECT_EQ(state.pressure, cutoff);
  EXPECT_LT(eos.raw_pressure(rho, e), cutoff);
}

TEST(MieGruneisenEos, RejectsNonPositiveReferenceDensity) {
  MieGruneisenParams bad;
  bad.rho0 = 0.0;
  EXPECT_THROW(MieGruneisenEos{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace awj::sph
