#include "sph_solver/jet_inlet.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sph_solver/jet_conditions.hpp"
#include "sph_solver/jet_generator.hpp"

namespace awj::sph {
namespace {

double abrasive_volume_fraction(const JetInlet& inlet, const Config& config) {
  // Grains are emitted apart (emit_grains): no lattice site is abrasive.
  if (!(inlet.abrasive_mass_flow > 0.0) || config.has_grains()) return 0.0;
  const double q_water = inlet.water_mass_flow / config.water().reference_density();
  const double q_abrasive = inlet.abrasive_mass_flow / config.materials.at(kAbrasive).reference_density();
  return q_abrasive / (q_abrasive + q_water);
}

}  // namespace

InletEmitter::InletEmitter(const JetInlet& inlet, const Config& config, std::uint64_t seed)
    : inlet_(inlet),
      section_(disc_lattice(inlet.diameter, inlet.spacing)),
      phi_(abrasive_volume_fraction(inlet, config)),
      stream_(phi_, seed),
      grain_engine_(seed) {
  perpendicular_basis(inlet.direction, u_, w_);
  period_ = inlet.spacing / inlet.speed;
  const double n = static_cast<double>(section_.size());
  water_mass_ = inlet.water_mass_flow * period_ / (n * (1.0 - phi_));
  rho_water_ = config.water().reference_density();
  radius_water_ = contact_radius(config.water(), inlet.spacing);
  if (phi_ > 0.0) {
    const FluidMaterial& abrasive = config.materials.at(kAbrasive);
    abrasive_mass_ = inlet.abrasive_mass_flow * period_ / (n * phi_);
    rho_abrasive_ = abrasive.reference_density();
    radius_abrasive_ = contact_radius(abrasive, inlet.spacing);
  }
  if (config.has_grains() && inlet.abrasive_mass_flow > 0.0) {
    grain_ = config.materials[kAbrasive];
    rho_abrasive_ = grain_.reference_density();
    grains_per_layer_ = inlet.abrasive_mass_flow * period_ / grain_.grain_mass();
  }
  const double q_total = inlet.water_mass_flow / rho_water_ +
                         (phi_ > 0.0 || grains_per_layer_ > 0.0 ? inlet.abrasive_mass_flow / rho_abrasive_ : 0.0);
  equivalent_diameter_ = full_density_diameter(q_total, inlet.speed);
  h_ = config.numerics.h_over_spacing * inlet.spacing;
  layer_material_.resize(section_.size());
}

std::size_t InletEmitter::emit(double t, Particles& q, std::int64_t& next_id) {
  std::size_t added = 0;
  const Eigen::Vector3d velocity = inlet_.speed * inlet_.direction + inlet_.traverse_velocity;
  while (true) {
    const double t_k = static_cast<double>(layers_) * period_;
    if (t_k > t || t_k > inlet_.stop_time) break;
    stream_.assign_layer(layer_material_);
    const Eigen::Vector3d centre = inlet_.centre + inlet_.traverse_velocity * t_k + velocity * (t - t_k);
    const std::size_t first = q.size();
    q.resize(first + section_.size());
    for (std::size_t s = 0; s < section_.size(); ++s) {
      const std::size_t k = first + s;
      const Eigen::Vector3d x = centre + section_[s].first * u_ + section_[s].second * w_;
      const bool abrasive = layer_material_[s] == kAbrasive;
      q.id[k] = next_id++;
      q.material[k] = layer_material_[s];
      q.x[k] = x.x(); q.y[k] = x.y(); q.z[k] = x.z();
      q.vx[k] = velocity.x(); q.vy[k] = velocity.y(); q.vz[k] = velocity.z();
      q.rho[k] = abrasive ? rho_abrasive_ : rho_water_;
      q.mass[k] = abrasive ? abrasive_mass_ : water_mass_;
      q.h[k] = q.h0[k] = h_;
      q.radius[k] = abrasive ? radius_abrasive_ : radius_water_;
    }
    added += section_.size();
    const std::size_t before = q.size();
    emit_grains(centre, velocity, q, next_id);
    added += q.size() - before;
    ++layers_;
  }
  return added;
}

void InletEmitter::emit_grains(const Eigen::Vector3d& centre, const Eigen::Vector3d& velocity, Particles& q,
                               std::int64_t& next_id) {
  if (!(grains_per_layer_ > 0.0)) return;
  const auto due = static_cast<std::uint64_t>(std::llround(grains_per_layer_ * static_cast<double>(layers_ + 1)));
  const double radius = 0.5 * inlet_.diameter;
  const std::size_t first = q.size();
  q.resize(first + (due - grains_));
  for (std::size_t k = first; grains_ < due; ++k, ++grains_) {
    const Eigen::Vector3d in_disc = random_point_in_disc(centre, radius, u_, w_, grain_engine_);
    const double ahead = inlet_.spacing * uniform_unit(grain_engine_);
    set_grain(q, k, next_id++, in_disc + ahead * inlet_.direction, velocity, grain_, h_);
  }
}

}  // namespace awj::sph
