#pragma once
// Weakly compressible SPH rates: density, velocity and internal energy.

#include <vector>

#include "sph_solver/config.hpp"
#include "sph_solver/eos.hpp"
#include "sph_solver/neighbour_grid.hpp"
#include "sph_solver/particles.hpp"

namespace awj::sph {

/// Sets p and c of every particle from its rho and e.
void update_pressure_and_sound_speed(Particles& particles, const MieGruneisenEos& eos);

/// SPH rate equations (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543;
/// cited by section), with grad W_ij = grad_i W(x_i - x_j, h_ij),
/// h_ij = (h_i + h_j)/2, v_ij = v_i - v_j, r_ij = x_i - x_j:
///   continuity (sect. 2):   drho_i/dt = sum_j m_j v_ij . grad W_ij
///   momentum   (sect. 3):   dv_i/dt  = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad W_ij
///   energy     (sect. 3, with the viscous term of sect. 4):
///                           de_i/dt  = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) v_ij . grad W_ij
///   artificial viscosity (sect. 4, eq. 4.1):
///     Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  if v_ij . r_ij < 0, else 0,
///     mu_ij = h_ij v_ij . r_ij / (r_ij^2 + eta^2 h_ij^2),  c_ij, rho_ij arithmetic means.
/// The acceleration is the internal one only (gravity and external forces are
/// added by the integrator). Every pairwise factor is built from symmetric
/// expressions so that the (j,i) term is bitwise the negative of the (i,j)
/// term; each particle gathers its own sum (no scatter, no atomics), and total
/// momentum is still conserved to round-off.
class FluidDynamics {
 public:
  explicit FluidDynamics(const Numerics& numerics) : numerics_(numerics) {}

  /// Fills ax, ay, az, drho_dt, de_dt from x, v, rho, p, c, mass, h; the grid
  /// must have been built from the same positions with cell size >= 2 max h.
  void compute_rates(Particles& particles, const NeighbourGrid& grid);

  /// max_j |mu_ij| per particle from the last compute_rates (time step).
  const std::vector<double>& max_abs_mu() const { return max_abs_mu_; }

 private:
  Numerics numerics_;
  std::vector<double> p_over_rho2_;  // p_i / rho_i^2, shared by all pairs of i
  std::vector<double> max_abs_mu_;
};

}  // namespace awj::sph
