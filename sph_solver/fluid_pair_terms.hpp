#pragma once
// The fluid-fluid pair terms of the SPH rate equations over one chunk of
// neighbours: the innermost loop of the solver, written so that it compiles
// to vector lanes (fluid_pair_terms.cpp).

#include <cstdint>

#include "sph_solver/config.hpp"

namespace awj::sph {

/// The fields of the fluid in the neighbour grid's slot order (index = slot).
/// material holds the material index as a double, so that every field is
/// gathered the same way.
struct FluidPairFields {
  const double *x, *y, *z, *vx, *vy, *vz, *rho, *c, *h, *mass, *p_over_rho2, *volume, *material;
  const double* hugoniot_slope = nullptr;  ///< the material's Us-up slope (Riemann SPH only)
};

/// The particle i whose sums are taken, and the coefficients of its pairs.
struct PairParticle {
  double x, y, z, vx, vy, vz, h, rho, c, p_over_rho2, material;
  double alpha, beta, eta2;
  double delta_c0;  ///< delta c0 of i's material; 0 switches density diffusion off
  bool riemann = false;  ///< the Riemann fluxes of Zhang, Hu & Adams 2017 instead of Pi_ij (alpha, beta unused)
  double hugoniot_slope = 0.0;  ///< of i's material (riemann_flux.hpp)
};

/// Sums over the pairs (i, j) of one chunk, added to by each chunk.
struct PairSums {
  double ax = 0.0, ay = 0.0, az = 0.0;  ///< -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad W_ij
  double divergence = 0.0;               ///< sum_j V_j v_ij . grad W_ij
  double diffusion = 0.0;                ///< the delta-SPH sum of drho_i/dt
  double de = 0.0;                       ///< 1/2 sum_j m_j (...) v_ij . grad W_ij
  double mu_max = 0.0;                   ///< max_j |mu_ij|
};

/// The particle concentration of particle shifting (particle_shifting.cpp)
/// over one chunk of neighbours: C_i = sum_j V_j W_ij, grad C_i = sum_j V_j
/// grad_i W_ij, the particle itself not included.
struct ConcentrationSums {
  double c = 0.0, gx = 0.0, gy = 0.0, gz = 0.0;
};

/// Adds the terms of the pairs (i, slots[k]), k < n, to sums: the equations
/// of fluid_dynamics.hpp (Monaghan 1992 momentum and energy with Pi_ij,
/// Monaghan 2005 continuity, Molteni & Colagrossi 2009 delta-SPH between
/// particles of one material; or, with i.riemann, the Riemann SPH of
/// fluid_dynamics.hpp). Every slot must be within the support radius
/// of the largest h; a pair beyond its own support 2 h_ij adds exactly zero.
/// uniform_h: every particle has h = h_uniform, so h_ij = h_uniform and its
/// factors are computed once (then fields.h is not read). concentration,
/// where not null, takes the pairs' concentration terms in the same loop
/// (as add_concentration_terms).
void add_fluid_pair_terms(Numerics::Kernel kernel, bool uniform_h, double h_uniform, const FluidPairFields& fields,
                          const PairParticle& i, const std::uint32_t* slots, std::uint32_t n, PairSums& sums,
                          ConcentrationSums* concentration = nullptr);

/// Adds the concentration terms of the pairs (i, slots[k]), k < n, to sums,
/// with V_j = fields.volume (zero for a grain, which so counts as no
/// water); the same requirements on the slots as add_fluid_pair_terms. For
/// a particle that skips the pair terms (numerics.ballistic_skip): the same
/// arithmetic as add_fluid_pair_terms's, in a loop of its own.
void add_concentration_terms(Numerics::Kernel kernel, bool uniform_h, double h_uniform, const FluidPairFields& fields,
                             const PairParticle& i, const std::uint32_t* slots, std::uint32_t n,
                             ConcentrationSums& sums);

}  // namespace awj::sph
