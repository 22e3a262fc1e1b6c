#include "sph_solver/fluid_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <omp.h>

#include "sph_solver/fluid_pair_terms.hpp"
#include "sph_solver/kernel.hpp"
#include "sph_solver/near_list.hpp"
#include "sph_solver/parallel.hpp"

namespace awj::sph {
// The farthest a pair can interact is support x the largest h: pairs beyond are skipped early.
double largest_smoothing_length(const double* h, std::ptrdiff_t count) {
  double h_max = 0.0;
#pragma omp parallel for reduction(max : h_max) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) h_max = std::max(h_max, h[i]);
  return h_max;
}

double smallest_smoothing_length(const double* h, std::ptrdiff_t count) {
  double h_min = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : h_min) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) h_min = std::min(h_min, h[i]);
  return h_min;
}

void update_pressure_and_sound_speed(Particles& particles, const std::vector<MaterialEos>& eos) {
  const auto count = static_cast<std::ptrdiff_t>(particles.size());
  double* p = particles.p.data();
  double* c = particles.c.data();
  const double* rho = particles.rho.data();
  const double* e = particles.e.data();
  const std::uint8_t* material = particles.material.data();
  const MaterialEos* table = eos.data();
#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const MieGruneisenEos::State state = table[material[i]].evaluate(rho[i], e[i]);
    p[i] = state.pressure;
    c[i] = state.sound_speed;
  }
}

void FluidDynamics::compute_rates(Particles& particles, const NeighbourGrid& grid, const WallParticles* walls,
                                  const NeighbourGrid* wall_grid, std::size_t wall_count,
                                  const VelocityPrediction& prediction) {
  // The kernel choice is hoisted out of the pair loop: one instantiation each.
  switch (numerics_.kernel) {
    case Numerics::Kernel::WendlandC2:
      compute_rates_with<WendlandC2Kernel>(particles, grid, walls, wall_grid, wall_count, prediction);
      return;
    case Numerics::Kernel::CubicSpline: break;
  }
  compute_rates_with<CubicSplineKernel>(particles, grid, walls, wall_grid, wall_count, prediction);
}

void FluidDynamics::compute_wall_pressure(WallParticles& walls, const Particles& particles, const NeighbourGrid& grid,
                                          const Eigen::Vector3d& gravity, const MaterialEos& eos) const {
  switch (numerics_.kernel) {
    case Numerics::Kernel::WendlandC2:
      compute_wall_pressure_with<WendlandC2Kernel>(walls, particles, grid, gravity, eos);
      return;
    case Numerics::Kernel::CubicSpline: break;
  }
  compute_wall_pressure_with<CubicSplineKernel>(walls, particles, grid, gravity, eos);
}

template <class KernelT>
void FluidDynamics::compute_wall_pressure_with(WallParticles& walls, const Particles& particles,
                                               const NeighbourGrid& grid, const Eigen::Vector3d& gravity,
                                               const MaterialEos& eos) const {
  const auto count = static_cast<std::ptrdiff_t>(walls.size());
  const auto fluid_count = static_cast<std::ptrdiff_t>(particles.size());
  constexpr double support = KernelT::support_factor;
  double h_max = largest_smoothing_length(particles.h.data(), fluid_count);
  h_max = std::max(h_max, walls.h_max);
  const double max_reach = support * h_max;
  const double gx = gravity.x(), gy = gravity.y(), gz = gravity.z();
  // p, rho, h of the fluid in the grid's slot order.
  FluidSlots& s = fluid_slots_;
  s.p.resize(particles.size()); s.rho.resize(particles.size()); s.h.resize(particles.size());
  const std::uint32_t* sorted = grid.sorted_particles();
#pragma omp parallel for schedule(static) if (fluid_count >= kMinParallelParticles)
  for (std::ptrdiff_t k = 0; k < fluid_count; ++k) {
    const std::uint32_t f = sorted[k];
    s.p[k] = particles.p[f]; s.rho[k] = particles.rho[f]; s.h[k] = particles.h[f];
  }
  const double* h = s.h.data();
  const double* p = s.p.data();
  const double* rho = s.rho.data();
  const double rho_no_fluid = eos.density_for_pressure(0.0);
#pragma omp parallel
  {
  NearList list;
#pragma omp for schedule(dynamic, 256)
  for (std::ptrdiff_t w = 0; w < count; ++w) {
    const double hw = walls.h[w];
    double sum_w = 0.0, sum_pw = 0.0, sum_rx = 0.0, sum_ry = 0.0, sum_rz = 0.0;
    for_each_pair_near(grid, walls.x[w], walls.y[w], walls.z[w], max_reach, kNoSlot, list,
                       [&](std::uint32_t f, double dx, double dy, double dz, double r2) {
      // dx = x_w - x_f, the r_wf of Adami et al. 2012 eq. (27); f is a slot.
      const double hwf = 0.5 * (hw + h[f]);
      const double reach = support * hwf;
      if (r2 >= reach * reach) return;
      const double kernel = KernelT::value(std::sqrt(r2), hwf);
      sum_w += kernel;
      sum_pw += p[f] * kernel;
      const double rk = rho[f] * kernel;
      sum_rx += rk * dx; sum_ry += rk * dy; sum_rz += rk * dz;
    });
    if (sum_w > 0.0) {
      const double pw = (sum_pw + gx * sum_rx + gy * sum_ry + gz * sum_rz) / sum_w;
      walls.p[w] = pw;
      walls.rho[w] = eos.density_for_pressure(pw);
    } else {
      walls.p[w] = 0.0;
      walls.rho[w] = rho_no_fluid;
    }
  }
  }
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
    if (skips(i)) {  // uniform velocity around it: the correction is zero
      dvx_out[i] = dvy_out[i] = dvz_out[i] = 0.0;
      continue;
    }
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
void FluidDynamics::compute_rates_with(Particles& particles, const NeighbourGrid& grid, const WallParticles* walls,
                                       const NeighbourGrid* wall_grid, std::size_t wall_count,
                                       const VelocityPrediction& prediction) {
  const std::size_t n = particles.size();
  const auto count = static_cast<std::ptrdiff_t>(n);
  // resize() only allocates when the particle count grows.
  max_abs_mu_.resize(n);

  // The fields of the pair terms in the grid's slot order: the neighbours of a
  // particle are then a few contiguous runs of memory. Index j below is a slot.
  FluidSlots& s = fluid_slots_;
  for (std::vector<double>* field : {&s.vx, &s.vy, &s.vz, &s.rho, &s.c, &s.h, &s.mass, &s.p_over_rho2, &s.volume, &s.slope})
    field->resize(n);
  s.material.resize(n);
  const std::uint32_t* sorted = grid.sorted_particles();
  // The velocity of the pair terms (compute_rates): v, or v predicted by a kick of prediction.dt.
  const double pdt = prediction.dt;
  const double pgx = prediction.gravity.x(), pgy = prediction.gravity.y(), pgz = prediction.gravity.z();
#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    const std::uint32_t i = sorted[k];
    const double inv_m = 1.0 / particles.mass[i];
    s.vx[k] = particles.vx[i] + pdt * (particles.ax[i] + pgx + particles.fx_ext[i] * inv_m);
    s.vy[k] = particles.vy[i] + pdt * (particles.ay[i] + pgy + particles.fy_ext[i] * inv_m);
    s.vz[k] = particles.vz[i] + pdt * (particles.az[i] + pgz + particles.fz_ext[i] * inv_m);
    s.rho[k] = particles.rho[i]; s.c[k] = particles.c[i]; s.h[k] = particles.h[i];
    s.material[k] = particles.material[i];  // exact as a double
    // A grain takes no part in the fluid's sums: zero mass and volume make
    // every term of its pairs zero (grain_forces.cpp couples it instead).
    const bool grain = particles.material[i] == grain_material_;
    s.mass[k] = grain ? 0.0 : particles.mass[i];
    s.p_over_rho2[k] = grain ? 0.0 : particles.p[i] / (particles.rho[i] * particles.rho[i]);
    s.volume[k] = grain ? 0.0 : particles.mass[i] / particles.rho[i];
    s.slope[k] = particles.material[i] < slope_.size() ? slope_[particles.material[i]] : 0.0;
  }
  const double* vx = s.vx.data();
  const double* vy = s.vy.data();
  const double* vz = s.vz.data();
  const double* rho = s.rho.data();
  const double* c = s.c.data();
  const double* mass = s.mass.data();
  const double* h = s.h.data();
  const double* p_over_rho2 = s.p_over_rho2.data();
  const double* volume = s.volume.data();
  const double* material = s.material.data();
  const double* sx = grid.sorted_x();
  const double* sy = grid.sorted_y();
  const double* sz = grid.sorted_z();
  double* ax = particles.ax.data();
  double* ay = particles.ay.data();
  double* az = particles.az.data();
  double* drho_dt = particles.drho_dt.data();
  double* de_dt = particles.de_dt.data();
  double* max_abs_mu = max_abs_mu_.data();

  const double alpha = numerics_.alpha;
  const double beta = numerics_.beta;
  const double eta2 = numerics_.eta2;
  // delta-SPH (Molteni & Colagrossi 2009): delta c0 per material, times h_ij per pair.
  const double delta = numerics_.delta;
  const bool diffuse = delta > 0.0;
  const double* c0 = c0_.data();
  constexpr double support = KernelT::support_factor;
  const double h_fluid_max = largest_smoothing_length(particles.h.data(), count);
  h_max_ = h_fluid_max;
  const double max_reach = support * h_fluid_max;

  const bool with_walls = walls != nullptr && wall_grid != nullptr && walls->size() > 0;
  const double wall_reach = with_walls ? support * std::max(h_fluid_max, walls->h_max) : 0.0;
  if (with_walls) {
    // The wall particles in the slot order of their grid, with the pair
    // factors that depend on the wall particle alone: m_w = rho_w V_w, p_w / rho_w^2.
    WallSlots& ws = wall_slots_;
    const std::size_t nw = walls->size();
    for (std::vector<double>* field : {&ws.h, &ws.mass, &ws.p_over_rho2, &ws.rho, &ws.volume}) field->resize(nw);
    ws.wall.resize(nw); ws.no_slip.resize(nw);
    const std::uint32_t* wall_sorted = wall_grid->sorted_particles();
#pragma omp parallel for schedule(static) if (static_cast<std::ptrdiff_t>(nw) >= kMinParallelParticles)
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(nw); ++k) {
      const std::uint32_t w = wall_sorted[k];
      const double rhow = walls->rho[w];
      ws.h[k] = walls->h[w];
      ws.rho[k] = rhow;
      ws.mass[k] = rhow * walls->volume[w];
      ws.p_over_rho2[k] = walls->p[w] / (rhow * rhow);
      ws.volume[k] = walls->volume[w];
      ws.wall[k] = walls->wall[w];
      ws.no_slip[k] = walls->no_slip[w];
    }
  }
  const double* wall_h = wall_slots_.h.data();
  const double* wall_rho = wall_slots_.rho.data();
  const double* wall_mass = wall_slots_.mass.data();
  const double* wall_pr = wall_slots_.p_over_rho2.data();
  const std::uint16_t* wall_index = wall_slots_.wall.data();
  const std::uint8_t* wall_no_slip = wall_slots_.no_slip.data();
  const double* wall_volume = wall_slots_.volume.data();

  // Particle shifting's concentration, C_i and grad C_i, summed here over
  // the rates' own neighbour lists (particle_shifting.cpp takes the shift
  // from them): a second pass over the neighbours was a third of the
  // solver's time on the default AWJM case.
  const bool concentration = numerics_.shifting > 0.0;
  for (std::vector<double>* field : {&concentration_, &concentration_gx_, &concentration_gy_, &concentration_gz_})
    field->assign(concentration ? n : 0, 0.0);
  double* c_out = concentration_.data();
  double* cgx_out = concentration_gx_.data();
  double* cgy_out = concentration_gy_.data();
  double* cgz_out = concentration_gz_.data();

  const int threads = omp_get_max_threads();
  wall_force_.assign(3 * wall_count, 0.0);
  wall_power_.assign(wall_count, 0.0);
  thread_sums_.assign(kWallSums * wall_count * static_cast<std::size_t>(threads), 0.0);

  // With one h for every particle and wall (h fixed, one spacing: the usual
  // case), h_ij = (h + h)/2 = h exactly, so the pair loops can take h_ij as a
  // constant: the kernel's factors of h are then computed once instead of per
  // pair.
  const double h_low = std::min(smallest_smoothing_length(particles.h.data(), count),
                                with_walls ? walls->h_min
                                           : std::numeric_limits<double>::infinity());
  const bool uniform_h = count > 0 && h_low == h_fluid_max && (!with_walls || wall_reach == max_reach);
  if (numerics_.ballistic_skip) mark_ballistic(grid, with_walls ? wall_grid : nullptr, max_reach, wall_reach);
  else ballistic_.clear(), ballistic_count_ = 0;
  const unsigned char* ballistic = ballistic_.empty() ? nullptr : ballistic_.data();
  const FluidPairFields fields{sx, sy, sz, vx, vy, vz, rho, c, h, mass, p_over_rho2, volume, material, s.slope.data()};
  auto pair_loop = [&](auto uniform_tag) {
  constexpr bool uniform = decltype(uniform_tag)::value;
#pragma omp parallel
  {
  double* my_sums = thread_sums_.data() + kWallSums * wall_count * static_cast<std::size_t>(omp_get_thread_num());
  NearList list;
  // Particles in slot order: neighbouring particles run on the same thread
  // one after the other and share their neighbours in cache.
#pragma omp for schedule(dynamic, 64)
  for (std::ptrdiff_t aa = 0; aa < count; ++aa) {
    const auto a = static_cast<std::uint32_t>(aa);  // slot of the particle
    const std::uint32_t i = sorted[a];
    const double xi = sx[a], yi = sy[a], zi = sz[a];
    const double vxi = vx[a], vyi = vy[a], vzi = vz[a];
    const double hi = h[a], rhoi = rho[a], ci = c[a], pri = p_over_rho2[a];
    // A grain: its rates are compute_grain_forces'. A ballistic particle:
    // its pair terms are zero (within the tolerance).
    const bool skipped = ballistic && ballistic[i];
    if (!(mass[a] > 0.0) || skipped) {
      ax[i] = ay[i] = az[i] = drho_dt[i] = de_dt[i] = max_abs_mu[i] = 0.0;
      if (!skipped || !concentration) continue;
    }
    // Candidates are pre-filtered at the largest support radius; the pair
    // terms of each chunk of them are one vector loop (fluid_pair_terms.cpp),
    // in which a pair beyond its own support 2 h_ij adds exactly zero. The
    // sums over j are taken in lane order, a change at round-off level.
    const PairParticle particle{xi, yi, zi, vxi, vyi, vzi, hi, rhoi, ci, pri, material[a],
                                alpha, beta, eta2, diffuse ? delta * c0[static_cast<std::size_t>(material[a])] : 0.0,
                                numerics_.scheme == Numerics::Scheme::Riemann, s.slope[a]};
    PairSums sums;
    ConcentrationSums near;
    for_each_near_list(grid, xi, yi, zi, max_reach, a, list, [&](const NearList& l, std::uint32_t m) {
      if (skipped)
        add_concentration_terms(numerics_.kernel, uniform, h_fluid_max, fields, particle, l.slot, m, near);
      else
        add_fluid_pair_terms(numerics_.kernel, uniform, h_fluid_max, fields, particle, l.slot, m, sums,
                             concentration ? &near : nullptr);
    });
    if (concentration) near.c += volume[a] * KernelT::value(0.0, hi);  // i's own share
    auto store_concentration = [&] {
      if (concentration) c_out[i] = near.c, cgx_out[i] = near.gx, cgy_out[i] = near.gy, cgz_out[i] = near.gz;
    };
    if (skipped) {  // no wall is near a ballistic particle (ballistic_skip.cpp)
      store_concentration();
      continue;
    }
    double axi = sums.ax, ayi = sums.ay, azi = sums.az, divergence = sums.divergence, dei = sums.de;
    double mu_max = sums.mu_max;
    const double drhoi = sums.diffusion;

    if (with_walls) {
      // Wall dummy particles (Adami et al. 2012): mass rho_w V_w, velocity 0.
      // w is a slot of the wall grid.
      const double mass_i = mass[a];
      for_each_pair_near(*wall_grid, xi, yi, zi, wall_reach, kNoSlot, list,
                         [&](std::uint32_t w, double dx, double dy, double dz, double r2) {
        const double hiw = uniform ? h_fluid_max : 0.5 * (hi + wall_h[w]);
        const double reach = support * hiw;
        if (r2 >= reach * reach) return;
        const double r = std::sqrt(r2);
        const double f = KernelT::gradient_factor(r, hiw);
        const double rhow = wall_rho[w];
        const double mw = wall_mass[w];
        const double v_dot_r = vxi * dx + vyi * dy + vzi * dz;
        const double mu = hiw * v_dot_r / (r2 + eta2 * hiw * hiw);
        mu_max = std::max(mu_max, std::abs(mu));
        // Pi_iw (no-slip walls, approaching pairs), selected rather than
        // branched on, as in fluid_pair_terms.cpp.
        const double pi_iw = (-alpha * ci * mu + beta * mu * mu) / (0.5 * (rhoi + rhow));
        const double viscosity = wall_no_slip[w] && v_dot_r < 0.0 ? pi_iw : 0.0;
        const double pair_f = (pri + wall_pr[w] + viscosity) * f;
        const double fx = -mw * pair_f * dx, fy = -mw * pair_f * dy, fz = -mw * pair_f * dz;
        axi += fx; ayi += fy; azi += fz;
        const double de_w = 0.5 * mw * pair_f * v_dot_r;
        double* wf = my_sums + kWallSums * wall_index[w];
        wf[0] += mass_i * fx; wf[1] += mass_i * fy; wf[2] += mass_i * fz;
        // The pair's power on the fluid, m_i (v_i . a_iw + de_iw) = -m_i de_iw:
        // the wall takes no share of the work (wall_power()).
        wf[3] -= mass_i * de_w;
        divergence += (mw / rhow) * f * v_dot_r;  // V_w, continuity as above
        dei += de_w;
        if (concentration) {
          // A wall's dummies count as water (particle_shifting.cpp).
          const double vw = wall_volume[w];
          near.c += vw * KernelT::value(r, hiw);
          near.gx += vw * f * dx; near.gy += vw * f * dy; near.gz += vw * f * dz;
        }
      });
    }
    store_concentration();

    ax[i] = axi; ay[i] = ayi; az[i] = azi;
    drho_dt[i] = drhoi + rhoi * divergence;
    de_dt[i] = dei;
    max_abs_mu[i] = mu_max;
  }
  }
  };
  if (uniform_h) pair_loop(std::true_type{});
  else pair_loop(std::false_type{});
  for (int t = 0; t < threads; ++t) {
    const double* sums = thread_sums_.data() + kWallSums * wall_count * static_cast<std::size_t>(t);
    for (std::size_t k = 0; k < wall_count; ++k) {
      for (std::size_t d = 0; d < 3; ++d) wall_force_[3 * k + d] += sums[kWallSums * k + d];
      wall_power_[k] += sums[kWallSums * k + 3];
    }
  }
}

}  // namespace awj::sph
