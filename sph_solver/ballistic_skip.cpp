// Which particles skip the pair loops (numerics.ballistic_skip): a fluid
// particle i whose every candidate neighbour j (the grid's slot ranges that
// cover its support, a superset of it) moves with it, at its density and
// near zero pressure, and with no wall particle near:
//   |v_j - v_i| <= tol (each component),  |rho_j - rho_i| <= rho tol / c,
//   |p_j| <= rho c tol / 2  (as p_j / rho_j^2 <= c tol / (2 rho)),
// the bounds of an acoustic disturbance of velocity amplitude tol
// (dp = rho c dv, drho = rho dv / c), rho and c those of a particle near i
// (the representative below). Every pair term of i then vanishes
// within the tolerance: the pressure term with p, the viscosity and the
// continuity with v_ij, the density diffusion with rho_i - rho_j; at tol = 0
// exactly, so a free-flying column is advanced as the full computation
// would advance it. A grain (mass 0 in the fluid's sums) neither makes nor
// breaks a neighbour's quiet; its own forces are compute_grain_forces'.
// The test is cheap where it matters: the slots (cell order) are first cut
// into runs of particles within tol / 2 of the run's first particle (its
// representative), so that a slot range of a support is checked a run at a
// time (one or two in a quiet region): particle a is quiet when every run
// that meets its support has its representative within tol / 2 of a, and
// then every particle of them is within tol of a.
// The test runs on the slots gathered for this very evaluation, so a
// particle that a differing neighbour has entered the support of rejoins
// the pair loop in that step. The XSPH correction of such a particle is
// zero too and is skipped; its particle shift is not: the shift's
// coefficient grows with |v| itself (particle_shifting.cpp), so it
// rearranges even a flying column's lattice (by up to 0.1 spacing in 200 steps
// of the 300 m/s column of tests/sph/ballistic_skip_test.cpp), and skipping
// it would change where the particles arrive.
#include <cmath>
#include <cstdint>

#include "sph_solver/fluid_dynamics.hpp"

namespace awj::sph {
namespace {

// Half the bounds of a representative r: tol / 2, rho_r tol / (2 c_r) and
// c_r tol / (2 rho_r) on p / rho^2.
struct Bounds {
  double v, rho, pr;
};

}  // namespace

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
  auto half_bounds = [&](std::size_t r) {
    return Bounds{0.5 * tol, 0.5 * rho[r] * tol / c[r], 0.5 * c[r] * tol / rho[r]};
  };
  auto within = [&](std::size_t k, std::size_t r, const Bounds& b) {
    return std::abs(vx[k] - vx[r]) <= b.v && std::abs(vy[k] - vy[r]) <= b.v && std::abs(vz[k] - vz[r]) <= b.v &&
           std::abs(rho[k] - rho[r]) <= b.rho && std::abs(pr[k]) <= b.pr;
  };
  // Runs in slot order: run_rep_[k] the representative of k's run, kNoRep
  // for a particle too loud to be anyone's neighbour in a quiet support
  // (c = 0 or |p| beyond its own bound: its run is itself and the grains
  // after it); run_end_[k] the first slot after the run. Grains join the
  // run they fall in (they are no one's neighbour in the fluid's sums).
  constexpr std::uint32_t kNoRep = 0xffffffffu;
  run_rep_.resize(n);
  run_end_.resize(n);
  std::size_t first = 0;
  std::uint32_t rep = kNoRep;
  bool loud = false;
  Bounds bounds{};
  auto close_run = [&](std::size_t end) {
    for (std::size_t k = first; k < end; ++k) {
      run_rep_[k] = loud ? kNoRep : rep;
      run_end_[k] = static_cast<std::uint32_t>(end);
    }
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (!(mass[k] > 0.0)) continue;  // a grain joins whichever run it is in
    if (rep != kNoRep && !loud && within(k, rep, bounds)) continue;
    if (rep != kNoRep) {  // k starts a run of its own
      close_run(k);
      first = k;
    }
    rep = static_cast<std::uint32_t>(k);
    loud = !(c[k] > 0.0);
    if (!loud) {
      bounds = half_bounds(k);
      loud = std::abs(pr[k]) > bounds.pr;
    }
  }
  close_run(n);

  const double* sx = grid.sorted_x();
  const double* sy = grid.sorted_y();
  const double* sz = grid.sorted_z();
  const std::uint32_t* sorted = grid.sorted_particles();
  const std::uint32_t* run_rep = run_rep_.data();
  const std::uint32_t* run_end = run_end_.data();
  unsigned char* out = ballistic_.data();
  std::size_t quiet_count = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : quiet_count)
  for (std::ptrdiff_t aa = 0; aa < count; ++aa) {
    const auto a = static_cast<std::size_t>(aa);
    if (!(mass[a] > 0.0) || run_rep[a] == kNoRep) continue;
    bool quiet = true;
    grid.for_each_slot_range_near(sx[a], sy[a], sz[a], reach, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end && quiet; k = run_end[k]) {
        // A loud particle's run is itself (and the grains after it): it
        // breaks the quiet.
        const std::uint32_t r = run_rep[k];
        quiet = r != kNoRep && within(a, r, half_bounds(r));
      }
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
