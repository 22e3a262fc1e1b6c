#include "sph_solver/eos.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace awj::sph {

MieGruneisenEos::MieGruneisenEos(const MieGruneisenParams& params, double pressure_cutoff)
    : params_(params), pressure_cutoff_(pressure_cutoff) {
  auto reject = [](const char* field, double value) {
    std::ostringstream message;
    message.precision(17);
    message << "MieGruneisenEos: " << field << " = " << value << " must be finite and > 0";
    throw std::invalid_argument(message.str());
  };
  if (!(params.rho0 > 0.0) || !std::isfinite(params.rho0)) reject("rho0", params.rho0);
  if (!(params.c0 > 0.0) || !std::isfinite(params.c0)) reject("c0", params.c0);
  if (std::isnan(pressure_cutoff)) throw std::invalid_argument("MieGruneisenEos: pressure_cutoff = nan");
}

// LS-DYNA *EOS_GRUNEISEN (Steinberg 1996, UCRL-MA-106439), see class comment.
double MieGruneisenEos::raw_pressure(double rho, double e) const {
  const MieGruneisenParams& m = params_;
  const double mu = rho / m.rho0 - 1.0;
  const double energy_per_initial_volume = m.rho0 * e;
  const double thermal = (m.gamma0 + m.a * mu) * energy_per_initial_volume;
  if (mu <= 0.0) return m.rho0 * m.c0 * m.c0 * mu + thermal;
  const double one_plus_mu = 1.0 + mu;
  const double numerator = m.rho0 * m.c0 * m.c0 * mu * (1.0 + (1.0 - 0.5 * m.gamma0) * mu - 0.5 * m.a * mu * mu);
  const double denominator = 1.0 - (m.s1 - 1.0) * mu - m.s2 * mu * mu / one_plus_mu -
                             m.s3 * mu * mu * mu / (one_plus_mu * one_plus_mu);
  return numerator / (denominator * denominator) + thermal;
}

// d/dmu of the formula above at constant E (E = rho0 e, and e is held fixed):
//   compression: dp/dmu = N'/D^2 - 2 N D'/D^3 + a E with
//     N  = rho0 C^2 (mu + (1 - g0/2) mu^2 - (a/2) mu^3),
//     N' = rho0 C^2 (1 + 2 (1 - g0/2) mu - (3/2) a mu^2),
//     D' = -(S1 - 1) - S2 (mu^2 + 2 mu)/(1 + mu)^2 - S3 (mu^3 + 3 mu^2)/(1 + mu)^3;
//   expansion:   dp/dmu = rho0 C^2 + a E.
// dp/drho = (1/rho0) dp/dmu since mu = rho/rho0 - 1.
double MieGruneisenEos::dp_drho_at_constant_e(double rho, double e) const {
  const MieGruneisenParams& m = params_;
  const double mu = rho / m.rho0 - 1.0;
  const double energy_per_initial_volume = m.rho0 * e;
  const double k = m.rho0 * m.c0 * m.c0;
  double dp_dmu = m.a * energy_per_initial_volume;
  if (mu <= 0.0) {
    dp_dmu += k;
  } else {
    const double b = 1.0 - 0.5 * m.gamma0;
    const double opm = 1.0 + mu;
    const double n = k * mu * (1.0 + b * mu - 0.5 * m.a * mu * mu);
    const double dn = k * (1.0 + 2.0 * b * mu - 1.5 * m.a * mu * mu);
    const double d = 1.0 - (m.s1 - 1.0) * mu - m.s2 * mu * mu / opm - m.s3 * mu * mu * mu / (opm * opm);
    const double dd = -(m.s1 - 1.0) - m.s2 * (mu * mu + 2.0 * mu) / (opm * opm) -
                      m.s3 * (mu * mu * mu + 3.0 * mu * mu) / (opm * opm * opm);
    dp_dmu += dn / (d * d) - 2.0 * n * dd / (d * d * d);
  }
  return dp_dmu / m.rho0;
}

double MieGruneisenEos::dp_de_at_constant_rho(double rho) const {
  const double mu = rho / params_.rho0 - 1.0;
  return params_.rho0 * (params_.gamma0 + params_.a * mu);
}

// Isentropic sound speed c^2 = dp/drho|_s = dp/drho|_e + (p/rho^2) dp/de|_rho
// (from de = p/rho^2 drho along an isentrope).
double MieGruneisenEos::raw_sound_speed_squared(double rho, double e) const {
  const double p = raw_pressure(rho, e);
  return dp_drho_at_constant_e(rho, e) + p / (rho * rho) * dp_de_at_constant_rho(rho);
}

MieGruneisenEos::State MieGruneisenEos::evaluate(double rho, double e) const {
  const double p = raw_pressure(rho, e);
  const double c2 = dp_drho_at_constant_e(rho, e) + p / (rho * rho) * dp_de_at_constant_rho(rho);
  const double c_min = min_sound_speed();
  // std::max(c2, floor) returns c2 when c2 is NaN, so a broken state stays NaN.
  const double c = std::sqrt(std::max(c2, c_min * c_min));
  return State{std::max(p, pressure_cutoff_), c};
}

}  // namespace awj::sph
