#pragma once
// Scenes and measures shared by the SPH tests.
#include <cmath>
#include <numbers>

#include "sph_solver/config.hpp"
#include "sph_solver/particles.hpp"

namespace awj::sph::test {

// Two 1 mm water columns at 100 m/s meeting 30 degrees off head-on, ~1900
// particles. The tips sit 2 spacings short of the common point so the
// columns start apart (closest pair 2.2 spacings) and collide within ~30 steps.
inline Config colliding_columns() {
  Config config;
  const double spacing = 1e-4, diameter = 1e-3, length = 1.2e-3, speed = 100.0, gap = 2e-4;
  const double angle = 150.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d a = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d b = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
  config.jets.push_back(JetColumn{-gap * a, a, diameter, length, speed, spacing});
  config.jets.push_back(JetColumn{-gap * b, b, diameter, length, speed, spacing});
  return config;
}

// sum m |v|: the scale against which momentum round-off is measured.
inline double momentum_scale(const Particles& q) {
  double sum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) sum += q.mass[i] * std::sqrt(q.vx[i] * q.vx[i] + q.vy[i] * q.vy[i] + q.vz[i] * q.vz[i]);
  return sum;
}

}  // namespace awj::sph::test
