#include "sph_solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "sph_solver/jet_generator.hpp"
#include "sph_solver/kernel.hpp"
#include "sph_solver/time_step.hpp"
#include "sph_solver/parallel.hpp"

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

namespace {

std::vector<MaterialEos> make_eos(const Config& config) {
  std::vector<MaterialEos> eos;
  for (const FluidMaterial& m : config.materials) eos.emplace_back(m);
  return eos;
}

// The Us-up slope S1 of each material's Hugoniot (the abrasive's linear
// polynomial EOS has none: 0), for the Riemann SPH's two-shock impedance.
std::vector<double> hugoniot_slopes(const Config& config) {
  std::vector<double> s;
  for (const FluidMaterial& m : config.materials) s.push_back(m.eos_kind == FluidMaterial::Eos::MieGruneisen ? m.eos.s1 : 0.0);
  return s;
}

std::vector<double> reference_sound_speeds(const Config& config) {
  std::vector<double> c0;
  for (const FluidMaterial& m : config.materials) c0.push_back(m.reference_sound_speed());
  return c0;
}

double largest(const std::vector<double>& values) {
  double largest = 0.0;
  for (double v : values) largest = std::max(largest, v);
  return largest;
}

// Support radius of the kernels (both 2h, see the static_assert below).
constexpr double kSupport = CubicSplineKernel::support_factor;
static_assert(CubicSplineKernel::support_factor == WendlandC2Kernel::support_factor,
              "the cell sizes below assume one support radius for every kernel");

}  // namespace

Solver::Solver(const Config& config)
    : config_(validated(config)),
      eos_(make_eos(config)),
      dynamics_(config.numerics, reference_sound_speeds(config), hugoniot_slopes(config)),
      particles_(generate_initial_particles(config)) {
  if (config.has_grains()) dynamics_.set_grains(kAbrasive, config.materials[kAbrasive].grain_diameter);
  next_id_ = static_cast<std::int64_t>(particles_.size());
  for (std::size_t k = 0; k < config.inlets.size(); ++k)
    inlets_.emplace_back(config.inlets[k], config, config.seed + config.jets.size() + k);
  if (!config.walls.empty()) {
    // Enough layers for the largest initial fluid smoothing length.
    double h_fluid = largest(particles_.h);
    for (const JetInlet& inlet : config.inlets) h_fluid = std::max(h_fluid, config.numerics.h_over_spacing * inlet.spacing);
    double h_wall = 0.0;
    for (const Wall& wall : config.walls) h_wall = std::max(h_wall, config.numerics.h_over_spacing * wall.spacing);
    walls_ = make_wall_particles(config.walls, config.numerics.h_over_spacing, kSupport * std::max(h_fluid, h_wall));
    wall_impulse_.assign(config.walls.size(), Eigen::Vector3d::Zero());
    wall_work_.assign(config.walls.size(), 0.0);
  }
  emit_and_remove(0.0);
  gravity_ = gravity_at(0.0);
  recompute_rates();
}

void Solver::recompute_rates(const VelocityPrediction& prediction) {
  const auto count = static_cast<std::ptrdiff_t>(particles_.size());
  rate_evaluations_ += count;
  const double* h = particles_.h.data();
  double h_max = 0.0;
#pragma omp parallel for reduction(max : h_max) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) h_max = std::max(h_max, h[i]);
  update_pressure_and_sound_speed(particles_, eos_);
  if (walls_.size() == 0) {
    // Cell edge = largest support radius, so the 27-cell stencil is complete.
    grid_.build(particles_, count > 0 ? kSupport * h_max : 1.0);
    dynamics_.compute_rates(particles_, grid_, nullptr, nullptr, 0, prediction);
    ballistic_evaluations_ += static_cast<long long>(dynamics_.ballistic_count());
    dynamics_.compute_grain_forces(particles_, grid_);
    dynamics_.compute_surface_mirror(particles_, grid_, planes_);
    add_surface_terms(1.0);
    return;
  }
  // Fluid-wall pairs reach as far as the larger of the two smoothing lengths.
  const double reach = kSupport * std::max(h_max, walls_.h_max);
  grid_.build(particles_, reach);
  // The walls never move: their grid is rebuilt only when h has grown past it
  // (its queries cut the cells to the actual reach, so a tight grid pays off).
  if (wall_grid_.reach() < reach) wall_grid_.build(walls_.x.data(), walls_.y.data(), walls_.z.data(), walls_.size(), reach);
  dynamics_.compute_wall_pressure(walls_, particles_, grid_, gravity_, eos_[kWater]);
  dynamics_.compute_rates(particles_, grid_, &walls_, &wall_grid_, config_.walls.size(), prediction);
  ballistic_evaluations_ += static_cast<long long>(dynamics_.ballistic_count());
  dynamics_.compute_grain_forces(particles_, grid_);
  dynamics_.compute_surface_mirror(particles_, grid_, planes_);
  add_surface_terms(1.0);
}

void Solver::add_surface_terms(double sign) {
  if (planes_.size() == 0) return;
  Particles& q = particles_;
#pragma omp parallel for schedule(static) if (static_cast<std::ptrdiff_t>(q.size()) >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(q.size()); ++i) {
    const std::int32_t e = q.surface_plane[i];
    if (e < 0) continue;
    q.ax[i] += sign * planes_.ax[e];
    q.ay[i] += sign * planes_.ay[e];
    q.az[i] += sign * planes_.az[e];
    q.drho_dt[i] += sign * planes_.drho[e];
    q.de_dt[i] += sign * planes_.de[e];
  }
}

void Solver::set_surface_planes(const std::vector<SurfacePlane>& planes) {
  // The terms of the old planes leave the rates of the last evaluation; the
  // new ones are taken with the grid and fields of that same evaluation.
  add_surface_terms(-1.0);
  planes_.clear();
  std::fill(particles_.surface_plane.begin(), particles_.surface_plane.end(), -1);
  for (const SurfacePlane& p : planes) {
    if (p.particle >= particles_.size()) reject("surface plane's particle index", static_cast<double>(p.particle));
    if (!(std::abs(p.normal.norm() - 1.0) < 1e-6)) reject("surface plane's normal length", p.normal.norm());
    if (particles_.surface_plane[p.particle] >= 0) reject("second surface plane for particle", static_cast<double>(p.particle));
    particles_.surface_plane[p.particle] = static_cast<std::int32_t>(planes_.add(p.point, p.normal, p.velocity));
  }
  dynamics_.compute_surface_mirror(particles_, grid_, planes_);
  add_surface_terms(1.0);
}

double Solver::stable_dt() const {
  return stable_time_step(particles_, dynamics_.max_abs_mu(), gravity_, config_.numerics.cfl);
}

int Solver::limiting_material() const {
  const std::ptrdiff_t i = limiting_particle(particles_, dynamics_.max_abs_mu(), gravity_);
  return i < 0 ? -1 : particles_.material[static_cast<std::size_t>(i)];
}

void Solver::half_kick(double half_dt) {
  Particles& q = particles_;
  const auto count = static_cast<std::ptrdiff_t>(q.size());
  const double gx = gravity_.x(), gy = gravity_.y(), gz = gravity_.z();
  double work = 0.0, gravity_work = 0.0, surface_work = 0.0;
  const std::int32_t* plane_of = planes_.size() > 0 ? q.surface_plane.data() : nullptr;
  // Each plane belongs to one particle: its impulse is written by one iteration.
#pragma omp parallel for schedule(static) reduction(+ : work, gravity_work, surface_work) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double inv_m = 1.0 / q.mass[i];
    const double vx0 = q.vx[i], vy0 = q.vy[i], vz0 = q.vz[i];
    q.vx[i] += half_dt * (q.ax[i] + gx + q.fx_ext[i] * inv_m);
    q.vy[i] += half_dt * (q.ay[i] + gy + q.fy_ext[i] * inv_m);
    q.vz[i] += half_dt * (q.az[i] + gz + q.fz_ext[i] * inv_m);
    work += 0.5 * half_dt * (q.fx_ext[i] * (vx0 + q.vx[i]) + q.fy_ext[i] * (vy0 + q.vy[i]) + q.fz_ext[i] * (vz0 + q.vz[i]));
    gravity_work += 0.5 * half_dt * q.mass[i] * (gx * (vx0 + q.vx[i]) + gy * (vy0 + q.vy[i]) + gz * (vz0 + q.vz[i]));
    q.rho[i] += half_dt * q.drho_dt[i];
    q.e[i] += half_dt * q.de_dt[i];
    // What the surface's mirror gave the particle in this kick (part of a).
    if (const std::int32_t e = plane_of ? plane_of[i] : -1; e >= 0) {
      planes_.jx[e] += half_dt * q.mass[i] * planes_.ax[e];
      planes_.jy[e] += half_dt * q.mass[i] * planes_.ay[e];
      planes_.jz[e] += half_dt * q.mass[i] * planes_.az[e];
      surface_work += half_dt * planes_.power[e];
    }
  }
  external_work_ += work;
  gravity_work_ += gravity_work;
  surface_work_ += surface_work;
  const std::vector<double>& force = dynamics_.wall_force();
  const std::vector<double>& power = dynamics_.wall_power();
  for (std::size_t k = 0; k < wall_impulse_.size(); ++k) {
    wall_impulse_[k] += half_dt * Eigen::Vector3d(force[3 * k], force[3 * k + 1], force[3 * k + 2]);
    wall_work_[k] += half_dt * power[k];
  }
  update_smoothing_length(half_dt);
}

void Solver::update_smoothing_length(double half_dt) {
  const Numerics& n = config_.numerics;
  if (n.smoothing_length == Numerics::SmoothingLength::Fixed) return;
  Particles& q = particles_;
  const auto count = static_cast<std::ptrdiff_t>(q.size());
  const bool density_form = n.smoothing_length == Numerics::SmoothingLength::Density;
  double rho_ref[2] = {0.0, 0.0};
  for (std::size_t m = 0; m < eos_.size(); ++m) rho_ref[m] = eos_[m].reference_density();
  constexpr double inverse_dimension = 1.0 / 3.0;
#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    double h = q.h[i];
    if (density_form) {
      // Wang et al. 2010 Eq. (8), d = 3: h = h0 (rho0 / rho)^(1/d).
      h = q.h0[i] * std::cbrt(rho_ref[q.material[i]] / q.rho[i]);
    } else {
      // Wang et al. 2010 Eq. (9): dh/dt = -(1/d) (h / rho) drho/dt.
      h -= half_dt * inverse_dimension * h / q.rho[i] * q.drho_dt[i];
    }
    // Bounds as LS-DYNA *SECTION_SPH HMIN, HMAX (scale factors of h0).
    q.h[i] = std::clamp(h, n.hmin * q.h0[i], n.hmax * q.h0[i]);
  }
}

void Solver::drift(double dt) {
  Particles& q = particles_;
  const auto count = static_cast<std::ptrdiff_t>(q.size());
  // Both corrections are taken at x^n (the positions of the last
  // recompute_rates), before any particle moves.
  const bool xsph = config_.numerics.xsph > 0.0, shifting = config_.numerics.shifting > 0.0;
  if (xsph) dynamics_.compute_xsph_correction(q, grid_);
  if (shifting) dynamics_.compute_particle_shift(q, planes_, dt);
  if (!xsph && !shifting) {
#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      q.x[i] += dt * q.vx[i];
      q.y[i] += dt * q.vy[i];
      q.z[i] += dt * q.vz[i];
    }
    return;
  }
  // XSPH (Monaghan 1989): move with v + dv_xsph from v^{n+1/2} at x^n;
  // shifting adds its displacement. v itself, and so the momentum, is
  // untouched.
  const double* dvx = xsph ? dynamics_.xsph_dvx().data() : nullptr;
  const double* dvy = xsph ? dynamics_.xsph_dvy().data() : nullptr;
  const double* dvz = xsph ? dynamics_.xsph_dvz().data() : nullptr;
  const double* sx = shifting ? dynamics_.shift_x().data() : nullptr;
  const double* sy = shifting ? dynamics_.shift_y().data() : nullptr;
  const double* sz = shifting ? dynamics_.shift_z().data() : nullptr;
#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    q.x[i] += dt * (q.vx[i] + (dvx ? dvx[i] : 0.0)) + (sx ? sx[i] : 0.0);
    q.y[i] += dt * (q.vy[i] + (dvy ? dvy[i] : 0.0)) + (sy ? sy[i] : 0.0);
    q.z[i] += dt * (q.vz[i] + (dvz ? dvz[i] : 0.0)) + (sz ? sz[i] : 0.0);
  }
}

void Solver::Flux::add(const Particles& q, std::size_t i) {
  const Eigen::Vector3d v(q.vx[i], q.vy[i], q.vz[i]);
  ++count;
  mass += q.mass[i];
  momentum += q.mass[i] * v;
  kinetic_energy += 0.5 * q.mass[i] * v.squaredNorm();
  internal_energy += q.mass[i] * q.e[i];
}

void Solver::emit_and_remove(double t) {
  Particles& q = particles_;
  for (InletEmitter& inlet : inlets_) {
    const std::size_t first = q.size();
    inlet.emit(t, q, next_id_);
    for (std::size_t i = first; i < q.size(); ++i) emitted_.add(q, i);
  }
  if (!config_.region.enabled) return;
  const Eigen::Vector3d lo = config_.region.lo, hi = config_.region.hi;
  keep_.resize(q.size());
  bool any_out = false;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const bool inside = q.x[i] >= lo.x() && q.x[i] <= hi.x() && q.y[i] >= lo.y() && q.y[i] <= hi.y() &&
                        q.z[i] >= lo.z() && q.z[i] <= hi.z();
    keep_[i] = inside ? 1 : 0;
    if (inside) continue;
    any_out = true;
    removed_.add(q, i);
  }
  if (any_out) q.compact(keep_);
}

Eigen::Vector3d Solver::gravity_at(double t) const {
  const double ramp = config_.gravity_ramp_time;
  if (!(ramp > 0.0) || t >= ramp) return config_.gravity;
  // Smooth start, g (1 - cos(pi t / T)) / 2 (the ramp of Adami et al. 2012, sect. 6, in smooth form).
  return config_.gravity * 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp));
}

void Solver::step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) reject("step dt", dt);
  half_kick(0.5 * dt);
  drift(dt);
  planes_.move(dt);
  emit_and_remove(time_ + dt);
  gravity_ = gravity_at(time_ + dt);
  // The rates at the predicted v^{n+1} (class comment).
  recompute_rates({0.5 * dt, gravity_});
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

double Solver::mass() const {
  CompensatedSum sum;
  for (double m : particles_.mass) sum.add(m);
  return sum.value();
}

double Solver::wall_work() const {
  CompensatedSum sum;
  for (double w : wall_work_) sum.add(w);
  return sum.value();
}

Eigen::Vector3d Solver::wall_force(std::size_t k) const {
  const std::vector<double>& f = dynamics_.wall_force();
  if (3 * k + 2 >= f.size()) return Eigen::Vector3d::Zero();
  return {f[3 * k], f[3 * k + 1], f[3 * k + 2]};
}

double Solver::max_pressure() const {
  if (particles_.size() == 0) return 0.0;
  return *std::max_element(particles_.p.begin(), particles_.p.end());
}

}  // namespace awj::sph
