#pragma once
// The equation of state of each particle material: Mie-Gruneisen water or the
// abrasive's linear polynomial EOS, behind one interface.

#include "sph_solver/config.hpp"
#include "sph_solver/eos.hpp"

namespace awj::sph {

/// Abrasive EOS of Wang et al. 2010, Eq. (16): p = C0^2 rho_mix mu with
/// mu = rho / rho_mix - 1 (Eq. 15), i.e. the linear polynomial EOS of Eq. (14)
/// with a1 = C0^2 rho_mix and every other coefficient zero, so the internal
/// energy does not enter p. Sound speed c = C0 (dp/drho = C0^2).
class LinearPolynomialEos {
 public:
  LinearPolynomialEos(const LinearPolynomialParams& params, double pressure_cutoff);
  MieGruneisenEos::State evaluate(double rho, double /*e*/) const {
    const double p = c0_ * c0_ * (rho - rho_mix_);
    return {p > cutoff_ ? p : cutoff_, c0_};
  }
  double rho_mix() const { return rho_mix_; }

 private:
  double rho_mix_, c0_, cutoff_;
};

/// One material's EOS: dispatches on FluidMaterial::eos_kind. Grains
/// (FluidMaterial::is_grain) are rigid solids outside the SPH sums: p = 0 and
/// c = 0, so that their sound speed sets no time step.
class MaterialEos {
 public:
  explicit MaterialEos(const FluidMaterial& material);

  MieGruneisenEos::State evaluate(double rho, double e) const {
    if (grain_) return {0.0, 0.0};
    return linear_ ? linear_eos_.evaluate(rho, e) : mie_.evaluate(rho, e);
  }
  /// The density at which p(rho, e = 0) = p (without the cutoff), by Newton's
  /// method on the monotonic p(rho); used for the pressure of wall particles.
  double density_for_pressure(double p) const;

  double reference_density() const { return rho_ref_; }
  double reference_sound_speed() const { return c_ref_; }

 private:
  bool linear_, grain_;
  MieGruneisenEos mie_;
  LinearPolynomialEos linear_eos_;
  double rho_ref_, c_ref_;
};

}  // namespace awj::sph
