#include "sph_solver/config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace awj::sph {
namespace {

[[noreturn]] void reject(const std::string& field, double value, const char* requirement) {
  std::ostringstream message;
  message.precision(17);
  message << "SPH config: " << field << " = " << value << " is invalid (" << requirement << ")";
  throw std::invalid_argument(message.str());
}

void require_positive(const std::string& field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) reject(field, value, "must be finite and > 0");
}

void require_non_negative(const std::string& field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) reject(field, value, "must be finite and >= 0");
}

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value)) reject(field, value, "must be finite");
}

}  // namespace

void validate_jet_column(const JetColumn& jet, const std::string& field) {
  for (int k = 0; k < 3; ++k) require_finite(field + ".tip[" + std::to_string(k) + "]", jet.tip[k]);
  require_positive(field + ".diameter", jet.diameter);
  require_positive(field + ".length", jet.length);
  require_positive(field + ".spacing", jet.spacing);
  require_non_negative(field + ".speed", jet.speed);
  if (jet.spacing > jet.diameter) reject(field + ".spacing", jet.spacing, "must not exceed diameter");
  const double norm = jet.direction.norm();
  // 1e-9 accepts directions normalised in single steps of double arithmetic.
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-9) reject(field + ".direction.norm()", norm, "direction must be a unit vector");
}

void validate_config(const Config& config) {
  const MieGruneisenParams& eos = config.material.eos;
  require_positive("material.eos.rho0", eos.rho0);
  require_positive("material.eos.c0", eos.c0);
  require_finite("material.eos.gamma0", eos.gamma0);
  require_finite("material.eos.a", eos.a);
  require_finite("material.eos.s1", eos.s1);
  require_finite("material.eos.s2", eos.s2);
  require_finite("material.eos.s3", eos.s3);
  if (std::isnan(config.material.pressure_cutoff)) reject("material.pressure_cutoff", config.material.pressure_cutoff, "must not be NaN");

  const Numerics& numerics = config.numerics;
  require_positive("numerics.h_over_spacing", numerics.h_over_spacing);
  require_positive("numerics.cfl", numerics.cfl);
  if (numerics.cfl > 1.0) reject("numerics.cfl", numerics.cfl, "must be <= 1");
  require_non_negative("numerics.alpha", numerics.alpha);
  require_non_negative("numerics.beta", numerics.beta);
  require_positive("numerics.eta2", numerics.eta2);
  if (numerics.kernel != Numerics::Kernel::CubicSpline && numerics.kernel != Numerics::Kernel::WendlandC2)
    reject("numerics.kernel", static_cast<double>(static_cast<int>(numerics.kernel)), "must be CubicSpline or WendlandC2");
  require_non_negative("numerics.delta", numerics.delta);
  if (numerics.delta > 1.0) reject("numerics.delta", numerics.delta, "must be in [0, 1]");
  require_non_negative("numerics.xsph", numerics.xsph);
  if (numerics.xsph > 1.0) reject("numerics.xsph", numerics.xsph, "must be in [0, 1]");

  for (int k = 0; k < 3; ++k) require_finite("gravity[" + std::to_string(k) + "]", config.gravity[k]);
  for (std::size_t j = 0; j < config.jets.size(); ++j) validate_jet_column(config.jets[j], "jets[" + std::to_string(j) + "]");
}

}  // namespace awj::sph
