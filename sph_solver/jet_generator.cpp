#include "sph_solver/jet_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "sph_solver/material_lottery.hpp"

namespace awj::sph {

void perpendicular_basis(const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& w) {
  // The helper axis is the coordinate axis least aligned with `axis`.
  Eigen::Index least_aligned = 0;
  axis.cwiseAbs().minCoeff(&least_aligned);
  const Eigen::Vector3d helper = Eigen::Vector3d::Unit(least_aligned);
  u = helper.cross(axis).normalized();
  w = axis.cross(u);
}

std::vector<std::pair<double, double>> disc_lattice(double diameter, double spacing) {
  const double radius = 0.5 * diameter;
  const auto reach = static_cast<long long>(std::floor(radius / spacing));
  std::vector<std::pair<double, double>> section;
  for (long long i = -reach; i <= reach; ++i)
    for (long long j = -reach; j <= reach; ++j) {
      const double a = static_cast<double>(i) * spacing, b = static_cast<double>(j) * spacing;
      // A relative 1e-12 slack keeps points exactly on the circle despite rounding.
      if (std::sqrt(a * a + b * b) <= radius * (1.0 + 1e-12)) section.emplace_back(a, b);
    }
  return section;
}

double contact_radius(const FluidMaterial& m, double spacing) {
  return m.particle_diameter > 0.0 ? 0.5 * m.particle_diameter : 0.5 * spacing;
}

Eigen::Vector3d random_point_in_disc(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& u,
                                     const Eigen::Vector3d& w, std::mt19937_64& engine) {
  const double r = radius * std::sqrt(uniform_unit(engine));
  const double angle = 2.0 * std::numbers::pi * uniform_unit(engine);
  return centre + r * std::cos(angle) * u + r * std::sin(angle) * w;
}

void set_grain(Particles& q, std::size_t k, std::int64_t id, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
               const FluidMaterial& grain, double h) {
  q.id[k] = id;
  q.material[k] = kAbrasive;
  q.x[k] = x.x(); q.y[k] = x.y(); q.z[k] = x.z();
  q.vx[k] = v.x(); q.vy[k] = v.y(); q.vz[k] = v.z();
  q.rho[k] = grain.reference_density();
  q.e[k] = 0.0;
  q.mass[k] = grain.grain_mass();
  q.h[k] = q.h0[k] = h;
  q.radius[k] = 0.5 * grain.grain_diameter;
}

namespace {

// The grains of one column (append_jet_column).
void append_column_grains(const JetColumn& jet, const Config& config, std::uint64_t seed, const Eigen::Vector3d& axis,
                          const Eigen::Vector3d& u, const Eigen::Vector3d& w, const Eigen::Vector3d& velocity,
                          Particles& particles) {
  const FluidMaterial& grain = config.materials[kAbrasive];
  const double radius = 0.5 * jet.diameter;
  const double column_volume = std::numbers::pi * radius * radius * jet.length;
  const auto count =
      static_cast<std::size_t>(std::llround(jet.abrasive_volume_fraction * column_volume / grain.grain_volume()));
  std::mt19937_64 engine(seed);
  const std::size_t first = particles.size();
  particles.resize(first + count);
  for (std::size_t k = first; k < first + count; ++k) {
    const Eigen::Vector3d in_disc = random_point_in_disc(jet.tip, radius, u, w, engine);
    const double behind = jet.length * uniform_unit(engine);
    set_grain(particles, k, static_cast<std::int64_t>(k), in_disc - behind * axis, velocity, grain,
              config.numerics.h_over_spacing * jet.spacing);
  }
}

}  // namespace

void append_jet_column(const JetColumn& jet, const Config& config, std::uint64_t seed, Particles& particles) {
  validate_jet_column(jet, "jet");
  const double s = jet.spacing;
  const double radius = 0.5 * jet.diameter;
  const auto layers = std::max<long long>(1, std::llround(jet.length / s));
  const std::vector<std::pair<double, double>> section = disc_lattice(jet.diameter, s);

  Eigen::Vector3d u, w;
  const Eigen::Vector3d axis = jet.direction;
  perpendicular_basis(axis, u, w);
  const Eigen::Vector3d velocity = jet.speed * axis + jet.traverse_velocity;

  const std::size_t first = particles.size();
  const std::size_t added = section.size() * static_cast<std::size_t>(layers);
  std::vector<std::uint8_t> material(added, kWater);
  const bool grains = config.has_grains() && jet.abrasive_volume_fraction > 0.0;
  if (jet.abrasive_volume_fraction > 0.0 && !grains) {
    if (!config.has_abrasive()) throw std::invalid_argument("append_jet_column: abrasive_volume_fraction > 0 needs an abrasive material");
    assign_materials(material, jet.abrasive_volume_fraction, seed);
  }
  // Site volume so that the column volume is pi R^2 L exactly (up to one rounding).
  const double site_volume = std::numbers::pi * radius * radius * jet.length / static_cast<double>(added);
  particles.resize(first + added);
  std::size_t k = first;
  for (long long layer = 0; layer < layers; ++layer) {
    const double behind = (static_cast<double>(layer) + 0.5) * s;
    for (const auto& [a, b] : section) {
      const Eigen::Vector3d position = jet.tip + a * u + b * w - behind * axis;
      const FluidMaterial& m = config.materials[material[k - first]];
      particles.id[k] = static_cast<std::int64_t>(k);
      particles.material[k] = material[k - first];
      particles.x[k] = position.x(); particles.y[k] = position.y(); particles.z[k] = position.z();
      particles.vx[k] = velocity.x(); particles.vy[k] = velocity.y(); particles.vz[k] = velocity.z();
      particles.rho[k] = m.reference_density();
      particles.e[k] = 0.0;
      particles.mass[k] = m.reference_density() * site_volume * (grains ? 1.0 - jet.abrasive_volume_fraction : 1.0);
      particles.h[k] = particles.h0[k] = config.numerics.h_over_spacing * s;
      particles.radius[k] = contact_radius(m, s);
      ++k;
    }
  }
  if (grains) append_column_grains(jet, config, seed, axis, u, w, velocity, particles);
}

void append_fluid_block(const FluidBlock& block, const Config& config, Particles& particles) {
  const double s = block.spacing;
  long long n[3];
  for (int d = 0; d < 3; ++d) n[d] = static_cast<long long>(std::floor((block.hi[d] - block.lo[d]) / s + 1e-9));
  const FluidMaterial& m = config.materials.at(block.material);
  const std::size_t first = particles.size();
  particles.resize(first + static_cast<std::size_t>(n[0] * n[1] * n[2]));
  std::size_t k = first;
  for (long long iz = 0; iz < n[2]; ++iz)
    for (long long iy = 0; iy < n[1]; ++iy)
      for (long long ix = 0; ix < n[0]; ++ix) {
        particles.id[k] = static_cast<std::int64_t>(k);
        particles.material[k] = block.material;
        particles.x[k] = block.lo.x() + (static_cast<double>(ix) + 0.5) * s;
        particles.y[k] = block.lo.y() + (static_cast<double>(iy) + 0.5) * s;
        particles.z[k] = block.lo.z() + (static_cast<double>(iz) + 0.5) * s;
        particles.vx[k] = block.velocity.x(); particles.vy[k] = block.velocity.y(); particles.vz[k] = block.velocity.z();
        particles.rho[k] = m.reference_density();
        particles.mass[k] = m.reference_density() * s * s * s;
        particles.h[k] = particles.h0[k] = config.numerics.h_over_spacing * s;
        particles.radius[k] = contact_radius(m, s);
        ++k;
      }
}

Particles generate_initial_particles(const Config& config) {
  validate_config(config);
  Particles particles;
  for (std::size_t j = 0; j < config.jets.size(); ++j) append_jet_column(config.jets[j], config, config.seed + j, particles);
  for (const FluidBlock& block : config.blocks) append_fluid_block(block, config, particles);
  return particles;
}

}  // namespace awj::sph
