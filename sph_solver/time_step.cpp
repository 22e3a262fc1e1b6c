#include "sph_solver/time_step.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "sph_solver/parallel.hpp"

namespace awj::sph {

namespace {

// The smaller of the force and sound limits of particle i, without the CFL factor.
double particle_limit(const Particles& q, const std::vector<double>& max_abs_mu, double gx, double gy, double gz,
                      std::ptrdiff_t i) {
  const double inv_m = 1.0 / q.mass[i];
  const double ax = q.ax[i] + gx + q.fx_ext[i] * inv_m;
  const double ay = q.ay[i] + gy + q.fy_ext[i] * inv_m;
  const double az = q.az[i] + gz + q.fz_ext[i] * inv_m;
  const double a = std::sqrt(ax * ax + ay * ay + az * az);
  const double sound = q.h[i] / (q.c[i] + max_abs_mu[i]);
  return a > 0.0 ? std::min(sound, std::sqrt(q.h[i] / a)) : sound;
}

}  // namespace

std::ptrdiff_t limiting_particle(const Particles& particles, const std::vector<double>& max_abs_mu,
                                 const Eigen::Vector3d& gravity) {
  assert(max_abs_mu.size() == particles.size());
  std::ptrdiff_t best = -1;
  double best_limit = std::numeric_limits<double>::infinity();
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(particles.size()); ++i) {
    const double limit = particle_limit(particles, max_abs_mu, gravity.x(), gravity.y(), gravity.z(), i);
    if (limit < best_limit) best_limit = limit, best = i;
  }
  return best;
}

double stable_time_step(const Particles& particles, const std::vector<double>& max_abs_mu,
                        const Eigen::Vector3d& gravity, double cfl) {
  const auto count = static_cast<std::ptrdiff_t>(particles.size());
  assert(max_abs_mu.size() == particles.size());
  const double gx = gravity.x(), gy = gravity.y(), gz = gravity.z();
  double limit = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : limit) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) limit = std::min(limit, particle_limit(particles, max_abs_mu, gx, gy, gz, i));
  return cfl * limit;
}

}  // namespace awj::sph
