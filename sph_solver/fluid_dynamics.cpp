#include "sph_solver/fluid_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sph_solver/kernel.hpp"

namespace awj::sph {
namespace {

// The farthest a pair can interact is support x the largest h: pairs beyond are skipped early.
double largest_smoothing_length(const double* h, std::ptrdiff_t count) {
  double h_max = 0.0;
#pragma omp parallel for reduction(max : h_max)
  for (std::ptrdiff_t i = 0; i < count; ++i) h_max = std::max(h_max, h[i]);
  return h_max;
}

}  // namespace

void update_pressure_and_sound_speed(Particles& particles, const MieGruneisenEos& eos) {
  const auto count = static_cast<std::ptrdiff_t>(particles.size());
  double* p = particles.p.data();
  double* c = particles.c.data();
  const double* rho = particles.rho.data();
  const double* e = particles.e.data();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const MieGruneisenEos::State state = eos.evaluate(rho[i], e[i]);
    p[i] = state.pressure;
    c[i] = state.sound_speed;
  }
}

void FluidDynamics::compute_rates(Particles& particles, const NeighbourGrid& grid) {
  // The kernel choice is hoisted out of the pair loop: one instantiation each.
  switch (numerics_.kernel) {
    case Numerics::Kernel::WendlandC2: compute_rates_with<WendlandC2Kernel>(particles, grid); return;
    case Numerics::Kernel::CubicSpline: break;
  }
  compute_rates_with<CubicSplineKernel>(particles, grid);
}

void FluidDynamics::compute_xsph_correction(const Particles& particles, const NeighbourGrid& grid) {
  switch (numerics_.kernel) {
    case Numerics::Kernel::WendlandC2: compute_xsph_with<WendlandC2Kernel>(particles, grid); return;
    case Numerics::Kernel::CubicSpline: break;
  }
  compute_xsph_with<CubicSplineKernel>(particles, grid);
}

template <class KernelT>
void FluidDynamics::compute_xsph_with(const Particles& particles, const NeighbourGrid& grid) {
  const std::size_t n = particles.size();
  const auto count = static_cast<std::ptrdiff_t>(n);
  xsph_dvx_.resize(n);
  xsph_dvy_.resize(n);
  xsph_dvz_.resize(n);
  double* dvx_out = xsph_dvx_.data();
  double* dvy_out = xsph_dvy_.data();
  double* dvz_out = xsph_dvz_.data();
  const double eps = numerics_.xsph;
  if (!(eps > 0.0)) {
    std::fill(xsph_dvx_.begin(), xsph_dvx_.end(), 0.0);
    std::fill(xsph_dvy_.begin(), xsph_dvy_.end(), 0.0);
    std::fill(xsph_dvz_.begin(), xsph_dvz_.end(), 0.0);
    return;
  }
  const double* vx = particles.vx.data();
  const double* vy = particles.vy.data();
  const double* vz = particles.vz.data();
  const double* rho = particles.rho.data();
  const double* mass = particles.mass.data();
  const double* h = particles.h.data();
  constexpr double support = KernelT::support_factor;
  const double max_reach = support * largest_smoothing_length(h, count);

#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t ii = 0; ii < count; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const double vxi = vx[i], vyi = vy[i], vzi = vz[i], hi = h[i], rhoi = rho[i];
    double sx = 0.0, sy = 0.0, sz = 0.0;
    grid.for_each_within(i, max_reach, [&](std::uint32_t j, double, double, double, double r2) {
      const double hij = 0.5 * (hi + h[j]);
      const double reach = support * hij;
      if (r2 >= reach * reach) return;
      // m_j W_ij / rho_ij, Monaghan 1989 (XSPH), rho_ij arithmetic mean.
      const double w = mass[j] * KernelT::value(std::sqrt(r2), hij) / (0.5 * (rhoi + rho[j]));
      sx += w * (vx[j] - vxi);
      sy += w * (vy[j] - vyi);
      sz += w * (vz[j] - vzi);
    });
    dvx_out[i] = eps * sx;
    dvy_out[i] = eps * sy;
    dvz_out[i] = eps * sz;
  }
}

template <class KernelT>
void FluidDynamics::compute_rates_with(Particles& particles, const NeighbourGrid& grid) {
  const std::size_t n = particles.size();
  const auto count = static_cast<std::ptrdiff_t>(n);
  // resize() only allocates when the particle count grows.
  p_over_rho2_.resize(n);
  max_abs_mu_.resize(n);

  const double* vx = particles.vx.data();
  const double* vy = particles.vy.data();
  const double* vz = particles.vz.data();
  const double* rho = particles.rho.data();
  const double* p = particles.p.data();
  const double* c = particles.c.data();
  const double* mass = particles.mass.data();
  const double* h = particles.h.data();
  double* ax = particles.ax.data();
  double* ay = particles.ay.data();
  double* az = particles.az.data();
  double* drho_dt = particles.drho_dt.data();
  double* de_dt = particles.de_dt.data();
  double* p_over_rho2 = p_over_rho2_.data();
  double* max_abs_mu = max_abs_mu_.data();

#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) p_over_rho2[i] = p[i] / (rho[i] * rho[i]);

  const double alpha = numerics_.alpha;
  const double beta = numerics_.beta;
  const double eta2 = numerics_.eta2;
  // delta-SPH (Molteni & Colagrossi 2009): delta c0, times h_ij per pair.
  const double diffusion = numerics_.delta * c0_;
  const bool diffuse = diffusion > 0.0;
  constexpr double support = KernelT::support_factor;
  const double max_reach = support * largest_smoothing_length(h, count);

#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t ii = 0; ii < count; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const double vxi = vx[i], vyi = vy[i], vzi = vz[i];
    const double hi = h[i], rhoi = rho[i], ci = c[i], pri = p_over_rho2[i];
    double axi = 0.0, ayi = 0.0, azi = 0.0, drhoi = 0.0, dei = 0.0, mu_max = 0.0;

    // Candidates are pre-filtered at the largest support radius; the exact
    // support 2 h_ij is tested below (h_ij <= h_max).
    grid.for_each_within(i, max_reach, [&](std::uint32_t j, double dx, double dy, double dz, double r2) {
      // dx = x_i - x_j is antisymmetric and r2 symmetric, bitwise.
      const double hij = 0.5 * (hi + h[j]);  // symmetric: + commutes
      const double reach = support * hij;
      if (r2 >= reach * reach) return;
      const double r = std::sqrt(r2);
      // grad W_ij = f * r_ij, kernel of kernel.hpp (cubic spline: Monaghan 1992 sect. 2).
      const double f = KernelT::gradient_factor(r, hij);
      const double dvx = vxi - vx[j], dvy = vyi - vy[j], dvz = vzi - vz[j];
      const double v_dot_r = dvx * dx + dvy * dy + dvz * dz;
      // mu_ij, Monaghan 1992 sect. 4 (with eq. 4.1).
      const double mu = hij * v_dot_r / (r2 + eta2 * hij * hij);
      mu_max = std::max(mu_max, std::abs(mu));
      double viscosity = 0.0;
      if (v_dot_r < 0.0) {
        // Pi_ij, Monaghan 1992 eq. (4.1), mean sound speed and density.
        const double c_ij = 0.5 * (ci + c[j]);
        const double rho_ij = 0.5 * (rhoi + rho[j]);
        viscosity = (-alpha * c_ij * mu + beta * mu * mu) / rho_ij;
      }
      const double pair = (pri + p_over_rho2[j]) + viscosity;  // symmetric
      const double mj = mass[j];
      const double pair_f = pair * f;
      // Momentum, Monaghan 1992 sect. 3, symmetric pressure form plus Pi_ij.
      axi -= mj * pair_f * dx;
      ayi -= mj * pair_f * dy;
      azi -= mj * pair_f * dz;
      // Continuity, Monaghan 1992 sect. 2: drho_i/dt = sum m_j v_ij.gradW_ij.
      drhoi += mj * f * v_dot_r;
      if (diffuse) {
        // delta-SPH, Molteni & Colagrossi 2009 eq. (5), r_ij = x_i - x_j:
        // delta h c0 2 (rho_i - rho_j) (r_ij . grad W_ij)/(r^2 + eta^2 h^2) V_j.
        const double rhoj = rho[j];
        drhoi += diffusion * hij * 2.0 * (rhoi - rhoj) * (f * r2) / (r2 + eta2 * hij * hij) * (mj / rhoj);
      }
      // Energy, Monaghan 1992 sect. 3-4: 1/2 sum m_j (..+Pi_ij) v_ij.gradW_ij.
      dei += 0.5 * mj * pair_f * v_dot_r;
    });

    ax[i] = axi; ay[i] = ayi; az[i] = azi;
    drho_dt[i] = drhoi;
    de_dt[i] = dei;
    max_abs_mu[i] = mu_max;
  }
}

}  // namespace awj::sph
