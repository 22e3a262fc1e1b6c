#include "sph_solver/config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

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

namespace {

void validate_vector(const std::string& field, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) require_finite(field + "[" + std::to_string(k) + "]", v[k]);
}

void validate_material(const FluidMaterial& m, const std::string& field) {
  if (m.eos_kind == FluidMaterial::Eos::MieGruneisen) {
    const MieGruneisenParams& eos = m.eos;
    require_positive(field + ".eos.rho0", eos.rho0);
    require_positive(field + ".eos.c0", eos.c0);
    require_finite(field + ".eos.gamma0", eos.gamma0);
    require_finite(field + ".eos.a", eos.a);
    require_finite(field + ".eos.s1", eos.s1);
    require_finite(field + ".eos.s2", eos.s2);
    require_finite(field + ".eos.s3", eos.s3);
  } else {
    const LinearPolynomialParams& eos = m.linear;
    require_positive(field + ".linear.solid_density", eos.solid_density);
    require_positive(field + ".linear.moisture_density", eos.moisture_density);
    require_positive(field + ".linear.c0", eos.c0);
    if (!(eos.moisture_fraction >= 0.0 && eos.moisture_fraction < 1.0))
      reject(field + ".linear.moisture_fraction", eos.moisture_fraction, "must be in [0, 1)");
  }
  if (std::isnan(m.pressure_cutoff)) reject(field + ".pressure_cutoff", m.pressure_cutoff, "must not be NaN");
  require_non_negative(field + ".particle_diameter", m.particle_diameter);
  require_non_negative(field + ".grain_diameter", m.grain_diameter);
}

// What the grain model (grain_forces.cpp) is made for: grains smaller than
// the water's smoothing length, which the kernel averages over (the
// point-particle assumption of SPH-DEM, Robinson, Ramaioli & Luding 2014,
// Int. J. Multiphase Flow 59:121), carried by the water of jets and inlets.
void validate_grains(const Config& config) {
  if (config.materials[kWater].is_grain())
    reject("materials[0].grain_diameter", config.materials[kWater].grain_diameter, "the water cannot be grains");
  if (!config.has_grains()) return;
  const double d = config.materials[kAbrasive].grain_diameter;
  if (!config.walls.empty()) reject("walls.size()", static_cast<double>(config.walls.size()), "grains do not interact with walls: no walls with abrasive grains");
  if (config.numerics.xsph > 0.0) reject("numerics.xsph", config.numerics.xsph, "must be 0 with abrasive grains");
  for (std::size_t j = 0; j < config.jets.size(); ++j) {
    const double h = config.numerics.h_over_spacing * config.jets[j].spacing;
    if (d > h) reject("jets[" + std::to_string(j) + "].spacing * h_over_spacing", h, "must be at least the grain diameter");
  }
  for (std::size_t k = 0; k < config.inlets.size(); ++k) {
    const double h = config.numerics.h_over_spacing * config.inlets[k].spacing;
    if (d > h) reject("inlets[" + std::to_string(k) + "].spacing * h_over_spacing", h, "must be at least the grain diameter");
  }
  for (std::size_t b = 0; b < config.blocks.size(); ++b) {
    const double h = config.numerics.h_over_spacing * config.blocks[b].spacing;
    if (d > h) reject("blocks[" + std::to_string(b) + "].spacing * h_over_spacing", h, "must be at least the grain diameter");
    if (config.blocks[b].material == kAbrasive) reject("blocks[" + std::to_string(b) + "].material", kAbrasive, "a block cannot be made of grains");
  }
}

void validate_material_code(const Config& config, const std::string& field, double code) {
  if (!(code >= 0.0 && code < static_cast<double>(config.materials.size())))
    reject(field, code, "names no material of the configuration");
}

}  // namespace

void validate_config(const Config& config) {
  if (config.materials.empty() || config.materials.size() > 2)
    reject("materials.size()", static_cast<double>(config.materials.size()), "must be 1 (water) or 2 (water, abrasive)");
  for (std::size_t m = 0; m < config.materials.size(); ++m) validate_material(config.materials[m], "materials[" + std::to_string(m) + "]");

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
  require_non_negative("numerics.ballistic_tolerance", numerics.ballistic_tolerance);
  require_non_negative("numerics.xsph", numerics.xsph);
  if (numerics.xsph > 1.0) reject("numerics.xsph", numerics.xsph, "must be in [0, 1]");

  if (!(numerics.hmin > 0.0 && numerics.hmin <= 1.0)) reject("numerics.hmin", numerics.hmin, "must be in (0, 1]");
  if (!(numerics.hmax >= 1.0 && std::isfinite(numerics.hmax))) reject("numerics.hmax", numerics.hmax, "must be finite and >= 1");

  validate_vector("gravity", config.gravity);
  require_non_negative("gravity_ramp_time", config.gravity_ramp_time);
  for (std::size_t j = 0; j < config.jets.size(); ++j) {
    const std::string field = "jets[" + std::to_string(j) + "]";
    validate_jet_column(config.jets[j], field);
    const double phi = config.jets[j].abrasive_volume_fraction;
    if (!(phi >= 0.0 && phi < 1.0)) reject(field + ".abrasive_volume_fraction", phi, "must be in [0, 1)");
    if (phi > 0.0 && !config.has_abrasive()) reject(field + ".abrasive_volume_fraction", phi, "needs an abrasive material");
    validate_vector(field + ".traverse_velocity", config.jets[j].traverse_velocity);
  }
  for (std::size_t b = 0; b < config.blocks.size(); ++b) {
    const FluidBlock& block = config.blocks[b];
    const std::string field = "blocks[" + std::to_string(b) + "]";
    validate_vector(field + ".lo", block.lo);
    validate_vector(field + ".hi", block.hi);
    validate_vector(field + ".velocity", block.velocity);
    require_positive(field + ".spacing", block.spacing);
    for (int k = 0; k < 3; ++k)
      if (!(block.hi[k] - block.lo[k] >= block.spacing)) reject(field + ".hi - lo", block.hi[k] - block.lo[k], "must hold at least one spacing along each axis");
    validate_material_code(config, field + ".material", block.material);
  }
  for (std::size_t w = 0; w < config.walls.size(); ++w) {
    const Wall& wall = config.walls[w];
    const std::string field = "walls[" + std::to_string(w) + "]";
    validate_vector(field + ".origin", wall.origin);
    validate_vector(field + ".edge_u", wall.edge_u);
    validate_vector(field + ".edge_v", wall.edge_v);
    require_positive(field + ".spacing", wall.spacing);
    const double area = wall.edge_u.cross(wall.edge_v).norm();
    if (!(area > 0.0)) reject(field + ".|edge_u x edge_v|", area, "the edges must not be parallel or zero");
  }
  for (std::size_t k = 0; k < config.inlets.size(); ++k) {
    const JetInlet& inlet = config.inlets[k];
    const std::string field = "inlets[" + std::to_string(k) + "]";
    validate_vector(field + ".centre", inlet.centre);
    validate_vector(field + ".traverse_velocity", inlet.traverse_velocity);
    const double norm = inlet.direction.norm();
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-9) reject(field + ".direction.norm()", norm, "direction must be a unit vector");
    require_positive(field + ".diameter", inlet.diameter);
    require_positive(field + ".speed", inlet.speed);
    require_positive(field + ".spacing", inlet.spacing);
    if (inlet.spacing > inlet.diameter) reject(field + ".spacing", inlet.spacing, "must not exceed diameter");
    require_positive(field + ".water_mass_flow", inlet.water_mass_flow);
    require_non_negative(field + ".abrasive_mass_flow", inlet.abrasive_mass_flow);
    if (inlet.abrasive_mass_flow > 0.0 && !config.has_abrasive()) reject(field + ".abrasive_mass_flow", inlet.abrasive_mass_flow, "needs an abrasive material");
    if (std::isnan(inlet.stop_time)) reject(field + ".stop_time", inlet.stop_time, "must not be NaN");
  }
  validate_grains(config);
  if (config.region.enabled) {
    validate_vector("region.lo", config.region.lo);
    validate_vector("region.hi", config.region.hi);
    for (int k = 0; k < 3; ++k)
      if (!(config.region.hi[k] > config.region.lo[k])) reject("region.hi - lo", config.region.hi[k] - config.region.lo[k], "must be > 0 along each axis");
  }
}

}  // namespace awj::sph
