// Abrasive grains as discrete particles carried by the water: the two-way
// coupled point-particle model of SPH-DEM (Robinson, Ramaioli & Luding 2014,
// Int. J. Multiphase Flow 59:121) with the forces of a dilute suspension
// (Crowe, Sommerfeld & Tsuji 1998, "Multiphase Flows with Droplets and
// Particles", ch. 4). A grain g of diameter d, volume V_g = pi d^3 / 6 and
// velocity v_g feels
//   F_g = 1/2 rho_f C_D (pi d^2 / 4) |u - v_g| (u - v_g)   (drag)
//         - V_g grad p                                      (pressure gradient,
//                                                            Maxey & Riley 1983)
// with C_D of Schiller & Naumann 1933, 24/Re (1 + 0.15 Re^0.687) up to
// Re = rho_f |u - v_g| d / mu = 1000 and 0.44 above (Clift, Grace & Weber
// 1978, "Bubbles, Drops and Particles", Table 5.2). The water's values at the
// grain are SPH sums over its water neighbours j, W_gj = W(x_g - x_j, h_gj),
// V_j = m_j / rho_j:
//   S = sum_j V_j W_gj                      (Shepard sum),
//   u = sum_j V_j v_j W_gj / S,             rho_f = sum_j m_j W_gj,
//   grad p = sum_j V_j (p_j - p_g) grad W_gj,   p_g = sum_j V_j p_j W_gj / S,
// so that rho_f fades where the grain leaves the water (spray carries it
// less), and grad p is exact for a linear field on a full kernel. The water
// takes -F_g, shared as w_j = V_j W_gj / S (sum w_j = 1): momentum is
// conserved exactly. The pair of forces changes the kinetic energy by
// F_g . v_g - sum_j w_j F_g . v_j = F_g . (v_g - u); the water's internal
// energy takes F_g . (u - v_g), shared by w_j, so kinetic plus internal
// energy is conserved too, as by the fluid pairs (fluid_dynamics.hpp). The
// velocities are those of the pair terms (VelocityPrediction).
// Not modelled: added mass, lift, grain-grain collisions (dilute: phi of a
// few per cent), the volume the grains displace (the water sites carry
// 1 - phi of their mass instead: jet_generator.hpp).
#include <cassert>
#include <cmath>
#include <numbers>

#include "sph_solver/fluid_dynamics.hpp"
#include "sph_solver/kernel.hpp"
#include "sph_solver/near_list.hpp"

namespace awj::sph {
namespace {

// Dynamic viscosity of water at 20 C [Pa s] (1.002 mPa s, CRC Handbook of
// Chemistry and Physics, "Viscosity of liquids"); it enters only below
// Re = 1000, a slip under 6 m/s for a 0.18 mm grain.
constexpr double kWaterViscosity = 1.002e-3;

// 1/2 rho_f C_D A |w| of the drag F = that times w, without dividing by Re:
// below Re = 1000 it is 3 pi mu d (1 + 0.15 Re^0.687) (Schiller & Naumann).
double drag_factor(double rho_f, double slip, double d) {
  const double re = rho_f * slip * d / kWaterViscosity;
  if (re <= 1000.0) return 3.0 * std::numbers::pi * kWaterViscosity * d * (1.0 + 0.15 * std::pow(re, 0.687));
  return 0.5 * rho_f * 0.44 * (0.25 * std::numbers::pi * d * d) * slip;
}

}  // namespace

void FluidDynamics::compute_grain_forces(Particles& particles, const NeighbourGrid& grid) {
  if (grain_material_ < 0) return;
  switch (numerics_.kernel) {
    case Numerics::Kernel::WendlandC2: compute_grain_forces_with<WendlandC2Kernel>(particles, grid); return;
    case Numerics::Kernel::CubicSpline: break;
  }
  compute_grain_forces_with<CubicSplineKernel>(particles, grid);
}

template <class KernelT>
void FluidDynamics::compute_grain_forces_with(Particles& q, const NeighbourGrid& grid) {
  const FluidSlots& s = fluid_slots_;
  assert(s.vx.size() == q.size());
  const std::uint32_t* sorted = grid.sorted_particles();
  const double* sx = grid.sorted_x();
  const double* sy = grid.sorted_y();
  const double* sz = grid.sorted_z();
  GrainSums& g = grain_sums_;
  g.slot.clear();  // keeps its capacity: no allocation once grown
  for (std::uint32_t a = 0; a < static_cast<std::uint32_t>(q.size()); ++a)
    if (!(s.mass[a] > 0.0)) g.slot.push_back(a);
  const std::size_t count = g.slot.size();
  for (std::vector<double>* field : {&g.fx, &g.fy, &g.fz, &g.ux, &g.uy, &g.uz, &g.shepard}) field->resize(count);
  if (count == 0) return;
  constexpr double support = KernelT::support_factor;
  const double max_reach = support * h_max_;  // compute_rates' (same particles)
  const double d = grain_diameter_;
  const double grain_volume = std::numbers::pi * d * d * d / 6.0;  // FluidMaterial::grain_volume()
  // The water neighbours j (slots) of grain slot a, with W and grad W / r_gj.
  auto for_each_water = [&](std::uint32_t a, NearList& list, auto&& visit) {
    const double hg = s.h[a];
    for_each_pair_near(grid, sx[a], sy[a], sz[a], max_reach, a, list,
                       [&](std::uint32_t j, double dx, double dy, double dz, double r2) {
      if (!(s.mass[j] > 0.0)) return;  // another grain
      const double hgj = 0.5 * (hg + s.h[j]);
      const double reach = support * hgj;
      if (r2 >= reach * reach) return;
      const double r = std::sqrt(r2);
      visit(j, dx, dy, dz, KernelT::value(r, hgj), KernelT::gradient_factor(r, hgj));
    });
  };
#pragma omp parallel
  {
  NearList list;
#pragma omp for schedule(dynamic, 16)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(count); ++k) {
    const std::uint32_t a = g.slot[k];
    double shepard = 0.0, ux = 0.0, uy = 0.0, uz = 0.0, rho_f = 0.0, pw = 0.0;
    double gpx = 0.0, gpy = 0.0, gpz = 0.0, g1x = 0.0, g1y = 0.0, g1z = 0.0;
    for_each_water(a, list, [&](std::uint32_t j, double dx, double dy, double dz, double w, double fk) {
      const double vw = s.volume[j] * w;
      const double pj = s.p_over_rho2[j] * s.rho[j] * s.rho[j];
      shepard += vw;
      ux += vw * s.vx[j]; uy += vw * s.vy[j]; uz += vw * s.vz[j];
      rho_f += s.mass[j] * w;
      pw += vw * pj;
      // grad W_gj = fk (x_g - x_j)
      const double vf = s.volume[j] * fk;
      gpx += vf * pj * dx; gpy += vf * pj * dy; gpz += vf * pj * dz;
      g1x += vf * dx; g1y += vf * dy; g1z += vf * dz;
    });
    double fx = 0.0, fy = 0.0, fz = 0.0, relaxation_rate = 0.0;
    if (shepard > 0.0) {
      ux /= shepard; uy /= shepard; uz /= shepard;
      const double wx = ux - s.vx[a], wy = uy - s.vy[a], wz = uz - s.vz[a];
      const double drag = drag_factor(rho_f, std::sqrt(wx * wx + wy * wy + wz * wz), d);
      relaxation_rate = drag / q.mass[sorted[a]];  // 1 / tau of the grain's slip
      const double pg = pw / shepard;
      fx = drag * wx - grain_volume * (gpx - pg * g1x);
      fy = drag * wy - grain_volume * (gpy - pg * g1y);
      fz = drag * wz - grain_volume * (gpz - pg * g1z);
    }
    g.fx[k] = fx; g.fy[k] = fy; g.fz[k] = fz;
    g.ux[k] = ux; g.uy[k] = uy; g.uz[k] = uz;
    g.shepard[k] = shepard;
    const std::uint32_t i = sorted[a];
    const double inv_m = 1.0 / q.mass[i];
    q.ax[i] = fx * inv_m; q.ay[i] = fy * inv_m; q.az[i] = fz * inv_m;
    // The step must resolve the slip's relaxation time tau = m_g / (drag
    // factor) too (explicit drag overshoots for dt > 2 tau): a grain has no
    // sound speed, so its max |mu| holds h / tau, and the sound limit of
    // time_step.hpp, cfl h / (c + max|mu|), becomes cfl tau.
    max_abs_mu_[i] = s.h[a] * relaxation_rate;
  }
  }
  // The reactions, grain by grain in a fixed order: a water particle near two
  // grains gets both, with no race and the same sum on any thread count.
  // Grains are few (a few per cent of the volume): this pass is cheap.
  NearList list;
  for (std::size_t k = 0; k < count; ++k) {
    if (!(g.shepard[k] > 0.0)) continue;
    const std::uint32_t a = g.slot[k];
    const double fx = g.fx[k], fy = g.fy[k], fz = g.fz[k];
    const double heat = fx * (g.ux[k] - s.vx[a]) + fy * (g.uy[k] - s.vy[a]) + fz * (g.uz[k] - s.vz[a]);
    const double inverse_shepard = 1.0 / g.shepard[k];
    for_each_water(a, list, [&](std::uint32_t j, double, double, double, double w, double) {
      const double share = s.volume[j] * w * inverse_shepard / s.mass[j];  // w_j / m_j
      const std::uint32_t i = sorted[j];
      q.ax[i] -= share * fx;
      q.ay[i] -= share * fy;
      q.az[i] -= share * fz;
      q.de_dt[i] += share * heat;
    });
  }
}

}  // namespace awj::sph
