#include "sph_solver/material_eos.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace awj::sph {

LinearPolynomialEos::LinearPolynomialEos(const LinearPolynomialParams& params, double pressure_cutoff)
    : rho_mix_(params.rho_mix()), c0_(params.c0), cutoff_(pressure_cutoff) {
  if (!(rho_mix_ > 0.0) || !(c0_ > 0.0) || !std::isfinite(rho_mix_) || !std::isfinite(c0_)) {
    std::ostringstream message;
    message << "LinearPolynomialEos: rho_mix = " << rho_mix_ << " and C0 = " << c0_ << " must be finite and > 0";
    throw std::invalid_argument(message.str());
  }
}

MaterialEos::MaterialEos(const FluidMaterial& m)
    : linear_(m.eos_kind == FluidMaterial::Eos::LinearPolynomial),
      grain_(m.is_grain()),
      mie_(m.eos, m.pressure_cutoff),
      linear_eos_(m.linear, m.pressure_cutoff),
      rho_ref_(m.reference_density()),
      c_ref_(m.reference_sound_speed()) {}

double MaterialEos::density_for_pressure(double p) const {
  if (linear_) return linear_eos_.rho_mix() + p / (c_ref_ * c_ref_);
  // Newton on p(rho) at e = 0, from the acoustic guess; p(rho) is monotonic
  // and convex in compression, so a handful of iterations reach round-off.
  double rho = rho_ref_ * (1.0 + p / (rho_ref_ * c_ref_ * c_ref_));
  const double rho_floor = 0.5 * rho_ref_;
  for (int it = 0; it < 8; ++it) {
    rho = std::max(rho, rho_floor);
    const double residual = mie_.raw_pressure(rho, 0.0) - p;
    const double slope = mie_.dp_drho_at_constant_e(rho, 0.0);
    const double step = residual / slope;
    rho -= step;
    if (std::abs(step) < 1e-14 * rho) break;
  }
  return std::max(rho, rho_floor);
}

}  // namespace awj::sph
