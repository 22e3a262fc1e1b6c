// The fluid mirrored across the coupled surface's tangent planes: the ghost
// particle method of Libersky et al. 1993 (J. Comput. Phys. 109:67) and
// Takeda, Miyama & Sekiya 1994 (Prog. Theor. Phys. 92:939), with each
// particle's own plane, as a wall of the fluid's own images. For particle i
// at distance d_i > 0 in front of its plane (point P, normal n, velocity
// v_w), every neighbour j in front of it, at d_j = (x_j - P) . n > 0, has the
// image
//   x_j' = x_j - 2 d_j n,   v_j' = v_j - 2 ((v_j - v_w) . n) n   (free slip),
// with max(p_j, 0), rho_j, m_j, h_j, c_j; i itself has one too. The images enter i's
// sums exactly as fluid neighbours do (fluid_dynamics.hpp: momentum with
// Pi_ij or the Riemann fluxes, continuity, energy; delta-SPH within one
// material). A
// particle next to the surface then has a full kernel: its pressure is held
// by the images' and its continuity sum counts the surface's approach. The
// images take no share of the work, so their power on i is the work of the
// surface on the fluid (booked as coupling work by Solver).
#include <algorithm>
#include <cassert>
#include <cmath>

#include "sph_solver/fluid_dynamics.hpp"
#include "sph_solver/kernel.hpp"
#include "sph_solver/near_list.hpp"
#include "sph_solver/riemann_flux.hpp"

namespace awj::sph {

void FluidDynamics::compute_surface_mirror(const Particles& particles, const NeighbourGrid& grid,
                                           SurfacePlanes& planes) {
  if (planes.size() == 0 || particles.surface_plane.size() != particles.size()) return;
  switch (numerics_.kernel) {
    case Numerics::Kernel::WendlandC2: compute_surface_mirror_with<WendlandC2Kernel>(particles, grid, planes); return;
    case Numerics::Kernel::CubicSpline: break;
  }
  compute_surface_mirror_with<CubicSplineKernel>(particles, grid, planes);
}

template <class KernelT>
void FluidDynamics::compute_surface_mirror_with(const Particles& particles, const NeighbourGrid& grid,
                                                SurfacePlanes& planes) {
  const auto count = static_cast<std::ptrdiff_t>(particles.size());
  const FluidSlots& s = fluid_slots_;
  assert(s.vx.size() == particles.size());
  const std::uint32_t* sorted = grid.sorted_particles();
  const double* sx = grid.sorted_x();
  const double* sy = grid.sorted_y();
  const double* sz = grid.sorted_z();
  constexpr double support = KernelT::support_factor;
  const double max_reach = support * h_max_;  // compute_rates' (same particles)
  const double alpha = numerics_.alpha, beta = numerics_.beta, eta2 = numerics_.eta2;
  const bool riemann = numerics_.scheme == Numerics::Scheme::Riemann;
  const std::int32_t* plane_of = particles.surface_plane.data();
  double* max_abs_mu = max_abs_mu_.data();
#pragma omp parallel
  {
  NearList list;
#pragma omp for schedule(dynamic, 16)
  for (std::ptrdiff_t aa = 0; aa < count; ++aa) {
    const auto a = static_cast<std::uint32_t>(aa);
    const std::uint32_t i = sorted[a];
    const std::int32_t e = plane_of[i];
    if (e < 0) continue;
    const double nx = planes.nx[e], ny = planes.ny[e], nz = planes.nz[e];
    const double wx = planes.vx[e], wy = planes.vy[e], wz = planes.vz[e];
    const double xi = sx[a], yi = sy[a], zi = sz[a];
    const double vxi = s.vx[a], vyi = s.vy[a], vzi = s.vz[a];
    const double hi = s.h[a], rhoi = s.rho[a], ci = s.c[a];
    // The surface pushes and never pulls (no adhesion, as the penalty
    // contact): water under tension leaves the surface instead (it cavitates
    // at about -0.1 MPa gauge) rather than being held to it, so the images
    // take the pressures clipped at zero.
    const double pri = std::max(s.p_over_rho2[a], 0.0);
    const double di = (xi - planes.px[e]) * nx + (yi - planes.py[e]) * ny + (zi - planes.pz[e]) * nz;
    double axi = 0.0, ayi = 0.0, azi = 0.0, divergence = 0.0, dei = 0.0, mu_max = 0.0, diffusion = 0.0;
    const double delta_c0 = numerics_.delta > 0.0 ? numerics_.delta * c0_[static_cast<std::size_t>(s.material[a])] : 0.0;
    // Behind its plane (the penalty contact pushes such a particle out) the
    // images would be on the fluid's side: none.
    // A grain (zero slot mass) has no images either: it is not fluid.
    if (di > 0.0 && s.mass[a] > 0.0) {
      for_each_pair_near(grid, xi, yi, zi, max_reach, kNoSlot, list,
                         [&](std::uint32_t j, double dx, double dy, double dz, double) {
        // (x_j - P) . n = d_i - (x_i - x_j) . n
        const double dj = di - (dx * nx + dy * ny + dz * nz);
        if (!(dj > 0.0) || !(s.mass[j] > 0.0)) return;  // no image of a grain (zero slot mass)
        // r_ij' = x_i - x_j' = (x_i - x_j) + 2 d_j n
        const double rx = dx + 2.0 * dj * nx, ry = dy + 2.0 * dj * ny, rz = dz + 2.0 * dj * nz;
        const double r2 = rx * rx + ry * ry + rz * rz;
        const double hij = 0.5 * (hi + s.h[j]);
        const double reach = support * hij;
        if (r2 >= reach * reach) return;
        const double vn = (s.vx[j] - wx) * nx + (s.vy[j] - wy) * ny + (s.vz[j] - wz) * nz;
        const double dvx = vxi - (s.vx[j] - 2.0 * vn * nx);
        const double dvy = vyi - (s.vy[j] - 2.0 * vn * ny);
        const double dvz = vzi - (s.vz[j] - 2.0 * vn * nz);
        const double v_dot_r = dvx * rx + dvy * ry + dvz * rz;
        const double r = std::sqrt(r2);
        const double fk = KernelT::gradient_factor(r, hij);
        const double mu = hij * v_dot_r / (r2 + eta2 * hij * hij);
        mu_max = std::max(mu_max, std::abs(mu));
        const double prj = std::max(s.p_over_rho2[j], 0.0);
        double pair_f, divergence_ij, work_ij;  // as in fluid_pair_terms.cpp
        if (riemann) {
          const double u_l = -(vxi * rx + vyi * ry + vzi * rz) / r;
          const double u_r = u_l + v_dot_r / r;  // the image's velocity along e: v_j' . r' = v_i . r' - v_dot_r
          const RiemannStar star = riemann_star({pri * rhoi * rhoi, rhoi, ci, u_l, s.slope[a]},
                                                {prj * s.rho[j] * s.rho[j], s.rho[j], s.c[j], u_r, s.slope[j]});
          const double flux = 2.0 * star.p / (rhoi * s.rho[j]);
          pair_f = flux * fk;
          divergence_ij = 2.0 * (u_l - star.u) * (-fk * r);
          work_ij = flux * divergence_ij;
        } else {
          // Pi_ij' (Monaghan 1992 eq. 4.1) for approaching pairs, as fluid pairs.
          const double pi_ij = (-alpha * 0.5 * (ci + s.c[j]) * mu + beta * mu * mu) / (0.5 * (rhoi + s.rho[j]));
          pair_f = (pri + prj + (v_dot_r < 0.0 ? pi_ij : 0.0)) * fk;
          divergence_ij = fk * v_dot_r;
          work_ij = pair_f * v_dot_r;
        }
        const double mj = s.mass[j];
        axi -= mj * pair_f * rx;
        ayi -= mj * pair_f * ry;
        azi -= mj * pair_f * rz;
        divergence += s.volume[j] * divergence_ij;
        if (delta_c0 > 0.0 && s.material[j] == s.material[a])
          diffusion += delta_c0 * hij * 2.0 * (rhoi - s.rho[j]) * (fk * r2) / (r2 + eta2 * hij * hij) * s.volume[j];
        dei += 0.5 * mj * work_ij;
      });
    }
    planes.ax[e] = axi;
    planes.ay[e] = ayi;
    planes.az[e] = azi;
    planes.drho[e] = rhoi * divergence + diffusion;
    planes.de[e] = dei;
    planes.power[e] = s.mass[a] * (vxi * axi + vyi * ayi + vzi * azi + dei);
    max_abs_mu[i] = std::max(max_abs_mu[i], mu_max);
  }
  }
}

}  // namespace awj::sph
