#include "sph_solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sph_solver/jet_generator.hpp"
#include "sph_solver/kernel.hpp"
#include "sph_solver/time_step.hpp"

namespace awj::sph {
namespace {

const Config& validated(const Config& config) {
  validate_config(config);
  return config;
}

[[noreturn]] void reject(const char* what, double value) {
  std::ostringstream message;
  message.precision(17);
  message << "Solver: " << what << " = " << value;
  throw std::invalid_argument(message.str());
}

/// Neumaier's compensated sum (Neumaier 1974, ZAMM 54:39): diagnostics are compared at 1e-12 relative,
/// so their own summation error must stay far below that.
class CompensatedSum {
 public:
  void add(double value) {
    const double t = sum_ + value;
    compensation_ += std::abs(sum_) >= std::abs(value) ? (sum_ - t) + value : (value - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0, compensation_ = 0.0;
};

}  // namespace

Solver::Solver(const Config& config)
    : config_(validated(config)),
      eos_(config.material.eos, config.material.pressure_cutoff),
      dynamics_(config.numerics, config.material.eos.c0),
      particles_(generate_jet_particles(config)) {
  recompute_rates();
}

void Solver::recompute_rates() {
  const auto count = static_cast<std::ptrdiff_t>(particles_.size());
  const double* h = particles_.h.data();
  double h_max = 0.0;
#pragma omp parallel for reduction(max : h_max)
  for (std::ptrdiff_t i = 0; i < count; ++i) h_max = std::max(h_max, h[i]);
  update_pressure_and_sound_speed(particles_, eos_);
  // Cell edge = largest support radius, so the 27-cell stencil is complete.
  static_assert(CubicSplineKernel::support_factor == WendlandC2Kernel::support_factor,
                "the cell size below assumes one support radius for every kernel");
  grid_.build(particles_, count > 0 ? CubicSplineKernel::support_factor * h_max : 1.0);
  dynamics_.compute_rates(particles_, grid_);
}

double Solver::stable_dt() const {
  return stable_time_step(particles_, dynamics_.max_abs_mu(), config_.gravity, config_.numerics.cfl);
}

void Solver::half_kick(double half_dt) {
  Particles& q = particles_;
  const auto count = static_cast<std::ptrdiff_t>(q.size());
  const double gx = config_.gravity.x(), gy = config_.gravity.y(), gz = config_.gravity.z();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double inv_m = 1.0 / q.mass[i];
    q.vx[i] += half_dt * (q.ax[i] + gx + q.fx_ext[i] * inv_m);
    q.vy[i] += half_dt * (q.ay[i] + gy + q.fy_ext[i] * inv_m);
    q.vz[i] += half_dt * (q.az[i] + gz + q.fz_ext[i] * inv_m);
    q.rho[i] += half_dt * q.drho_dt[i];
    q.e[i] += half_dt * q.de_dt[i];
  }
}

void Solver::drift(double dt) {
  Particles& q = particles_;
  const auto count = static_cast<std::ptrdiff_t>(q.size());
  if (config_.numerics.xsph > 0.0) {
    // XSPH (Monaghan 1989): move with v + dv_xsph from v^{n+1/2} at x^n; the
    // grid is still that of x^n (built by the last recompute_rates). v itself,
    // and so the momentum, is untouched.
    dynamics_.compute_xsph_correction(q, grid_);
    const double* dvx = dynamics_.xsph_dvx().data();
    const double* dvy = dynamics_.xsph_dvy().data();
    const double* dvz = dynamics_.xsph_dvz().data();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      q.x[i] += dt * (q.vx[i] + dvx[i]);
      q.y[i] += dt * (q.vy[i] + dvy[i]);
      q.z[i] += dt * (q.vz[i] + dvz[i]);
    }
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    q.x[i] += dt * q.vx[i];
    q.y[i] += dt * q.vy[i];
    q.z[i] += dt * q.vz[i];
  }
}

void Solver::step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) reject("step dt", dt);
  half_kick(0.5 * dt);
  drift(dt);
  recompute_rates();
  half_kick(0.5 * dt);
  // p and c of the end-of-step state (the rates above used the half step).
  update_pressure_and_sound_speed(particles_, eos_);
  time_ += dt;
  ++steps_;
}

int Solver::advance_to(double t_end) {
  if (!std::isfinite(t_end) || t_end < time_) reject("advance_to t_end (must be finite and >= time())", t_end);
  int taken = 0;
  while (time_ < t_end) {
    double dt = stable_dt();
    if (std::isnan(dt) || !(dt > 0.0)) throw std::runtime_error("Solver: stable time step is not positive; the SPH state has broken down");
    const double remaining = t_end - time_;
    const bool last = !(dt < remaining);  // also true for dt = +inf (no particles)
    if (last) dt = remaining;
    step(dt);
    ++taken;
    if (last) {
      time_ = t_end;  // remove the rounding of the accumulated sum
      break;
    }
  }
  return taken;
}

void Solver::clear_external_forces() {
  std::fill(particles_.fx_ext.begin(), particles_.fx_ext.end(), 0.0);
  std::fill(particles_.fy_ext.begin(), particles_.fy_ext.end(), 0.0);
  std::fill(particles_.fz_ext.begin(), particles_.fz_ext.end(), 0.0);
}

// The diagnostics run sequentially so their values do not depend on the
// number of threads.
Eigen::Vector3d Solver::momentum() const {
  CompensatedSum px, py, pz;
  const Particles& q = particles_;
  for (std::size_t i = 0; i < q.size(); ++i) {
    px.add(q.mass[i] * q.vx[i]);
    py.add(q.mass[i] * q.vy[i]);
    pz.add(q.mass[i] * q.vz[i]);
  }
  return {px.value(), py.value(), pz.value()};
}

double Solver::kinetic_energy() const {
  CompensatedSum sum;
  const Particles& q = particles_;
  for (std::size_t i = 0; i < q.size(); ++i)
    sum.add(0.5 * q.mass[i] * (q.vx[i] * q.vx[i] + q.vy[i] * q.vy[i] + q.vz[i] * q.vz[i]));
  return sum.value();
}

double Solver::internal_energy() const {
  CompensatedSum sum;
  const Particles& q = particles_;
  for (std::size_t i = 0; i < q.size(); ++i) sum.add(q.mass[i] * q.e[i]);
  return sum.value();
}

double Solver::max_pressure() const {
  if (particles_.size() == 0) return 0.0;
  return *std::max_element(particles_.p.begin(), particles_.p.end());
}

}  // namespace awj::sph
