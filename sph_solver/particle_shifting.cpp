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
// C and grad C are summed by compute_rates over its own neighbour lists
// (fluid_pair_terms.cpp, add_concentration_terms; the walls' dummies in its
// wall loop), at the positions x^n and with the volumes m/rho of that
// evaluation, the one the step's drift starts from: the shift costs no
// neighbour search of its own (as DualSPHysics takes its shifting terms in
// its force interaction). Here the shift is taken from them with the
// particle's velocity and h at the drift.
//
// Positions only: v, and so the momentum and kinetic energy, are untouched.
#include <cassert>
#include <cmath>

#include "sph_solver/fluid_dynamics.hpp"
#include "sph_solver/parallel.hpp"

namespace awj::sph {

void FluidDynamics::compute_particle_shift(const Particles& particles, const SurfacePlanes& planes, double dt) {
  const std::size_t n = particles.size();
  const auto count = static_cast<std::ptrdiff_t>(n);
  shift_x_.assign(n, 0.0);
  shift_y_.assign(n, 0.0);
  shift_z_.assign(n, 0.0);
  const double coefficient = numerics_.shifting;
  if (!(coefficient > 0.0) || n == 0) return;
  assert(concentration_.size() == n && "compute_rates summed C and grad C of these particles");
  const std::uint8_t* material = particles.material.data();
  const int grain = grain_material_;
  const bool planes_set = particles.surface_plane.size() == n;
#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t ii = 0; ii < count; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (material[i] == grain) continue;  // a grain is not fluid: it keeps its path
    const double c = concentration_[i], gx = concentration_gx_[i], gy = concentration_gy_[i],
                 gz = concentration_gz_[i];
    const std::int32_t plane = planes_set ? particles.surface_plane[i] : -1;
    if (plane < 0 && c < kShiftFreeSurface) continue;
    const double hi = particles.h[i];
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

}  // namespace awj::sph
