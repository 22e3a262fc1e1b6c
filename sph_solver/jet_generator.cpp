#include "sph_solver/jet_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace awj::sph {
namespace {

// Two unit vectors completing `axis` to an orthonormal basis. The helper axis
// is the coordinate axis least aligned with `axis`, so axis-aligned jets get
// exact coordinate vectors.
void perpendicular_basis(const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& w) {
  Eigen::Index least_aligned = 0;
  axis.cwiseAbs().minCoeff(&least_aligned);
  const Eigen::Vector3d helper = Eigen::Vector3d::Unit(least_aligned);
  u = helper.cross(axis).normalized();
  w = axis.cross(u);
}

}  // namespace

void append_jet_column(const JetColumn& jet, double rho0, double h_over_spacing, Particles& particles) {
  validate_jet_column(jet, "jet");
  if (!(rho0 > 0.0)) throw std::invalid_argument("append_jet_column: rho0 = " + std::to_string(rho0) + " must be > 0");
  if (!(h_over_spacing > 0.0)) throw std::invalid_argument("append_jet_column: h_over_spacing = " + std::to_string(h_over_spacing) + " must be > 0");

  const double s = jet.spacing;
  const double radius = 0.5 * jet.diameter;
  const auto layers = std::max<long long>(1, std::llround(jet.length / s));
  // Lattice offsets of one cross-section, radius <= D/2 (a relative 1e-12
  // slack keeps points exactly on the circle despite rounding).
  const auto reach = static_cast<long long>(std::floor(radius / s));
  std::vector<std::pair<double, double>> section;
  for (long long i = -reach; i <= reach; ++i)
    for (long long j = -reach; j <= reach; ++j) {
      const double a = static_cast<double>(i) * s, b = static_cast<double>(j) * s;
      if (std::sqrt(a * a + b * b) <= radius * (1.0 + 1e-12)) section.emplace_back(a, b);
    }

  Eigen::Vector3d u, w;
  const Eigen::Vector3d axis = jet.direction;
  perpendicular_basis(axis, u, w);
  const Eigen::Vector3d velocity = jet.speed * axis;

  const std::size_t first = particles.size();
  const std::size_t added = section.size() * static_cast<std::size_t>(layers);
  // Mass so that the column mass is rho0 pi R^2 L exactly (up to one rounding).
  const double column_mass = rho0 * std::numbers::pi * radius * radius * jet.length;
  const double particle_mass = column_mass / static_cast<double>(added);
  particles.resize(first + added);
  std::size_t k = first;
  for (long long layer = 0; layer < layers; ++layer) {
    const double behind = (static_cast<double>(layer) + 0.5) * s;
    for (const auto& [a, b] : section) {
      const Eigen::Vector3d position = jet.tip + a * u + b * w - behind * axis;
      particles.id[k] = static_cast<std::int64_t>(k);
      particles.x[k] = position.x(); particles.y[k] = position.y(); particles.z[k] = position.z();
      particles.vx[k] = velocity.x(); particles.vy[k] = velocity.y(); particles.vz[k] = velocity.z();
      particles.rho[k] = rho0;
      particles.e[k] = 0.0;
      particles.mass[k] = particle_mass;
      particles.h[k] = h_over_spacing * s;
      particles.radius[k] = 0.5 * s;
      ++k;
    }
  }
}

Particles generate_jet_particles(const Config& config) {
  validate_config(config);
  Particles particles;
  for (const JetColumn& jet : config.jets) append_jet_column(jet, config.material.eos.rho0, config.numerics.h_over_spacing, particles);
  return particles;
}

}  // namespace awj::sph
