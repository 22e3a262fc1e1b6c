// Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012, J. Comput.
// Phys. 231:1499; with the diffusion coefficient of Skillen, Lind, Stansby &
// Rogers 2013, Comput. Methods Appl. Mech. Engrg. 265:163, eq. 12):
//   delta r_i = -D_i grad C_i,   D_i = A h_i |v_i| dt,
//   C_i = sum_j V_j W_ij (the particle concentration, self included),
//   grad C_i = sum_j V_j grad_i W_ij,
// the sums over the water and the rigid walls' dummy particles (V = m/rho,
// V_w = spacing^3), so that a wall looks full and no particle is drawn
// toward it. A particle moves down its concentration gradient, toward the
// gaps of a disordered lattice, and the lattice stays ordered where the
// viscosity is too low to do it (docs/cases.md, "jet_on_wall").
//
// Near a free surface C falls and grad C points into the fluid; shifting
// along it would spread the fluid outward. Lind et al. 2012 (sect. 3.3)
// shift a particle there only tangentially, and not at all on the surface
// itself: C_i < 0.8 (the kernel threshold of Chrono::FSI's free surface; on
// a cubic lattice at h = 1.3 spacings the top layer has 0.77) none;
// 0.8 <= C_i < 0.95 the component along grad C removed. With the normal
// taken from grad C itself, as here, that removes the whole shift (to
// round-off): in that band a particle is not shifted either. A tangential
// shift needs a normal from another operator (the renormalised one of
// delta+-SPH, Sun et al. 2017, J. Comput. Phys. 340); changing it changes
// every low-viscosity result, and is left to a change that re-measures them. A
// particle next to the coupled surface (one with a surface plane) is shifted
// only along its plane: the surface's images are not in C, and the contact
// must not see particles pushed into it. The shift of one step is at most
// 0.05 h, so that a particle of a splash, where C is far from smooth, is
// not thrown across its kernel.
//
// Positions only: v, and so the momentum and kinetic energy, are untouched.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "sph_solver/fluid_dynamics.hpp"
#include "sph_solver/kernel.hpp"
#include "sph_solver/near_list.hpp"
#include "sph_solver/parallel.hpp"

namespace awj::sph {

void FluidDynamics::compute_particle_shift(const Particles& particles, const NeighbourGrid& grid,
                                           const WallParticles* walls, const NeighbourGrid* wall_grid,
                                           const SurfacePlanes& planes, double dt) {
  switch (numerics_.kernel) {
    case Numerics::Kernel::WendlandC2:
      compute_particle_shift_with<WendlandC2Kernel>(particles, grid, walls, wall_grid, planes, dt);
      return;
    case Numerics::Kernel::CubicSpline: break;
  }
  compute_particle_shift_with<CubicSplineKernel>(particles, grid, walls, wall_grid, planes, dt);
}

template <class KernelT>
void FluidDynamics::compute_particle_shift_with(const Particles& particles, const NeighbourGrid& grid,
                                                const WallParticles* walls, const NeighbourGrid* wall_grid,
                                                const SurfacePlanes& planes, double dt) {
  const std::size_t n = particles.size();
  const auto count = static_cast<std::ptrdiff_t>(n);
  shift_x_.assign(n, 0.0);
  shift_y_.assign(n, 0.0);
  shift_z_.assign(n, 0.0);
  const double coefficient = numerics_.shifting;
  if (!(coefficient > 0.0) || n == 0) return;
  constexpr double support = KernelT::support_factor;
  const double* h = particles.h.data();
  const double* mass = particles.mass.data();
  const double* rho = particles.rho.data();
  const std::uint8_t* material = particles.material.data();
  const int grain = grain_material_;
  const bool with_walls = walls != nullptr && wall_grid != nullptr && walls->size() > 0;
  const double h_fluid = largest_smoothing_length(h, count);
  const double max_reach = support * h_fluid;
  const double wall_reach = with_walls ? support * std::max(h_fluid, walls->h_max) : 0.0;
  const bool planes_set = particles.surface_plane.size() == n;
  // The neighbours' fields in slot order, the particles taken in slot order
  // and the candidates filtered by the rates' compacting distance test
  // (near_list.hpp, eight at a time): the pair loop streams through memory
  // the grid has sorted by cell. It was 40 % of the SPH solver's time on
  // awjm_coarse_100MPa as a one-candidate-at-a-time loop in particle order;
  // the sums are the same but for r^2, which the vector test may contract to
  // fused multiply-adds (a round-off difference, the rates' own r^2).
  assert(grid.size() == n && "every particle has a slot in the grid of x^n");
  const std::uint32_t* sorted = grid.sorted_particles();
  shift_volume_.resize(n);
  shift_h_.resize(n);
  shift_grain_.resize(n);
#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    const std::uint32_t j = sorted[k];
    shift_volume_[k] = mass[j] / rho[j];
    shift_h_[k] = h[j];
    shift_grain_[k] = material[j] == grain;
  }
  const double* slot_x = grid.sorted_x();
  const double* slot_y = grid.sorted_y();
  const double* slot_z = grid.sorted_z();
  const double* volume = shift_volume_.data();
  const double* hs = shift_h_.data();
  const std::uint8_t* is_grain = shift_grain_.data();
#pragma omp parallel
  {
  NearList list;
#pragma omp for schedule(dynamic, 64)
  for (std::ptrdiff_t aa = 0; aa < count; ++aa) {
    const auto a = static_cast<std::uint32_t>(aa);  // slot of the particle
    const std::size_t i = sorted[a];
    if (is_grain[a]) continue;  // a grain is not fluid: it keeps its path
    const double hi = hs[a];
    double c = volume[a] * KernelT::value(0.0, hi);
    double gx = 0.0, gy = 0.0, gz = 0.0;
    // The candidates within the largest reach, compacted (near_list.hpp).
    for_each_pair_near(grid, slot_x[a], slot_y[a], slot_z[a], max_reach, a, list,
                       [&](std::uint32_t k, double dx, double dy, double dz, double r2) {
      if (is_grain[k]) return;
      const double hij = 0.5 * (hi + hs[k]);
      const double reach = support * hij;
      if (r2 >= reach * reach) return;
      const double r = std::sqrt(r2);
      const double vj = volume[k];
      c += vj * KernelT::value(r, hij);
      const double f = vj * KernelT::gradient_factor(r, hij);
      gx += f * dx; gy += f * dy; gz += f * dz;
    });
    if (with_walls) {
      wall_grid->for_each_near(particles.x[i], particles.y[i], particles.z[i], wall_reach,
                               [&](std::uint32_t w, double dx, double dy, double dz, double r2) {
        const double hiw = 0.5 * (hi + walls->h[w]);
        const double reach = support * hiw;
        if (r2 >= reach * reach) return;
        const double r = std::sqrt(r2);
        c += walls->volume[w] * KernelT::value(r, hiw);
        const double f = walls->volume[w] * KernelT::gradient_factor(r, hiw);
        gx += f * dx; gy += f * dy; gz += f * dz;
      });
    }
    const std::int32_t plane = planes_set ? particles.surface_plane[i] : -1;
    if (plane < 0 && c < kShiftFreeSurface) continue;
    const double speed = std::sqrt(particles.vx[i] * particles.vx[i] + particles.vy[i] * particles.vy[i] +
                                   particles.vz[i] * particles.vz[i]);
    const double diffusion = coefficient * hi * speed * dt;
    double sx = -diffusion * gx, sy = -diffusion * gy, sz = -diffusion * gz;
    auto remove_along = [&](double ux, double uy, double uz) {  // u a unit vector
      const double along = sx * ux + sy * uy + sz * uz;
      sx -= along * ux; sy -= along * uy; sz -= along * uz;
    };
    if (plane >= 0) {
      const auto e = static_cast<std::size_t>(plane);
      remove_along(planes.nx[e], planes.ny[e], planes.nz[e]);
    } else if (c < kShiftInterior) {
      const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
      if (g > 0.0) remove_along(gx / g, gy / g, gz / g);
    }
    const double length = std::sqrt(sx * sx + sy * sy + sz * sz), largest = kMaxShiftPerStep * hi;
    const double scale = length > largest ? largest / length : 1.0;
    shift_x_[i] = scale * sx;
    shift_y_[i] = scale * sy;
    shift_z_[i] = scale * sz;
  }
  }
}

}  // namespace awj::sph
