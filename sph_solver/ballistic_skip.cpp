// Which particles skip the pair loops (numerics.ballistic_skip): a fluid
// particle i whose every candidate neighbour j (the grid's slot ranges that
// cover its support, a superset of it) moves with it, at its density and
// near zero pressure, and with no wall particle near:
//   |v_j - v_i| <= tol (each component),  |rho_j - rho_i| <= rho_i tol / c_i,
//   |p_j| <= rho_i c_i tol  (as p_j / rho_j^2 <= c_i tol / rho_i),
// the bounds of an acoustic disturbance of velocity amplitude tol
// (dp = rho c dv, drho = rho dv / c). Every pair term of i then vanishes
// within the tolerance: the pressure term with p, the viscosity and the
// continuity with v_ij, the density diffusion with rho_i - rho_j; at tol = 0
// exactly, so a free-flying column is advanced as the full computation
// would advance it. A grain (mass 0 in the fluid's sums) neither makes nor
// breaks a neighbour's quiet; its own forces are compute_grain_forces'.
// The test runs on the slots gathered for this very evaluation, so a
// particle that a differing neighbour has entered the support of rejoins
// the pair loop in that step. The XSPH correction of such a particle is
// zero too and is skipped; its particle shift is not: the shift's
// coefficient grows with |v| itself (particle_shifting.cpp), so it
// rearranges even a flying column's lattice (by up to 0.1 spacing in 200 steps
// of the 300 m/s column of tests/sph/ballistic_skip_test.cpp), and skipping
// it would change where the particles arrive.
#include <cmath>

#include "sph_solver/fluid_dynamics.hpp"

namespace awj::sph {

void FluidDynamics::mark_ballistic(const NeighbourGrid& grid, const NeighbourGrid* wall_grid, double reach,
                                   double wall_reach) {
  const FluidSlots& s = fluid_slots_;
  const std::size_t n = s.vx.size();
  const auto count = static_cast<std::ptrdiff_t>(n);
  ballistic_.assign(n, 0);
  const double tol = numerics_.ballistic_tolerance;
  const double* vx = s.vx.data();
  const double* vy = s.vy.data();
  const double* vz = s.vz.data();
  const double* rho = s.rho.data();
  const double* c = s.c.data();
  const double* mass = s.mass.data();
  const double* pr = s.p_over_rho2.data();
  const double* sx = grid.sorted_x();
  const double* sy = grid.sorted_y();
  const double* sz = grid.sorted_z();
  const std::uint32_t* sorted = grid.sorted_particles();
  unsigned char* out = ballistic_.data();
  std::size_t quiet_count = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : quiet_count)
  for (std::ptrdiff_t aa = 0; aa < count; ++aa) {
    const auto a = static_cast<std::size_t>(aa);
    if (!(mass[a] > 0.0) || !(c[a] > 0.0)) continue;
    const double tol_rho = rho[a] * tol / c[a], tol_pr = c[a] * tol / rho[a];
    if (std::abs(pr[a]) > tol_pr) continue;
    bool quiet = true;
    grid.for_each_slot_range_near(sx[a], sy[a], sz[a], reach, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end && quiet; ++k)
        quiet = !(mass[k] > 0.0) ||
                (std::abs(vx[k] - vx[a]) <= tol && std::abs(vy[k] - vy[a]) <= tol && std::abs(vz[k] - vz[a]) <= tol &&
                 std::abs(rho[k] - rho[a]) <= tol_rho && std::abs(pr[k]) <= tol_pr);
    });
    if (quiet && wall_grid != nullptr)
      wall_grid->for_each_slot_range_near(sx[a], sy[a], sz[a], wall_reach,
                                          [&](std::uint32_t begin, std::uint32_t end) { quiet = quiet && begin == end; });
    if (!quiet) continue;
    out[sorted[a]] = 1;
    ++quiet_count;
  }
  ballistic_count_ = quiet_count;
}

}  // namespace awj::sph
