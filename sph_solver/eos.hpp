#pragma once
// Mie-Gruneisen equation of state for water.

#include <limits>

#include "sph_solver/config.hpp"

namespace awj::sph {

/// Mie-Gruneisen EOS in the LS-DYNA *EOS_GRUNEISEN form (Steinberg 1996,
/// UCRL-MA-106439; LS-DYNA Keyword Manual, *EOS_GRUNEISEN). With
/// mu = rho/rho0 - 1 and E = rho0 e (internal energy per initial volume):
///   mu > 0:  p = rho0 C^2 mu [1 + (1 - g0/2) mu - (a/2) mu^2] / D^2 + (g0 + a mu) E,
///            D = 1 - (S1 - 1) mu - S2 mu^2/(mu + 1) - S3 mu^3/(mu + 1)^2
///   mu <= 0: p = rho0 C^2 mu + (g0 + a mu) E.
/// Sound speed (isentropic): c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho, both
/// derivatives analytic. (Wang et al. 2010 print this EOS as their Eq. (10)
/// in a garbled form; this is the form used here.)
class MieGruneisenEos {
 public:
  /// Floor of the sound speed as a fraction of C. In tension (mu < 0, p < 0)
  /// the thermodynamic c^2 falls and can become negative; without a floor the
  /// sound speed would be NaN and the time step and artificial viscosity
  /// would lose their meaning. 5% of C keeps both defined there.
  static constexpr double min_sound_speed_fraction = 0.05;

  struct State {
    double pressure;     ///< with the cutoff applied
    double sound_speed;  ///< with the floor applied
  };

  explicit MieGruneisenEos(const MieGruneisenParams& params,
                           double pressure_cutoff = -std::numeric_limits<double>::infinity());

  /// Pressure of the formula above, no cutoff.
  double raw_pressure(double rho, double e) const;
  /// dp/drho at constant specific energy e = (1/rho0) dp/dmu|_E.
  double dp_drho_at_constant_e(double rho, double e) const;
  /// dp/de at constant density = rho0 (g0 + a mu).
  double dp_de_at_constant_rho(double rho) const;
  /// c^2 from the analytic derivatives and raw_pressure, no floor.
  double raw_sound_speed_squared(double rho, double e) const;

  /// Pressure = max(raw_pressure, cutoff); the sound speed is computed from the
  /// raw pressure (thermodynamically consistent) and then floored.
  State evaluate(double rho, double e) const;
  double pressure(double rho, double e) const { return evaluate(rho, e).pressure; }
  double sound_speed(double rho, double e) const { return evaluate(rho, e).sound_speed; }

  const MieGruneisenParams& params() const { return params_; }
  double pressure_cutoff() const { return pressure_cutoff_; }
  double min_sound_speed() const { return min_sound_speed_fraction * params_.c0; }

 private:
  MieGruneisenParams params_;
  double pressure_cutoff_;
};

}  // namespace awj::sph
