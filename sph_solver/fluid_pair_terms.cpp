#include "sph_solver/fluid_pair_terms.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "sph_solver/riemann_flux.hpp"

// The pair loop is compiled for AVX-512 and AVX2 besides the baseline and
// picked when the program starts (GCC function multiversioning), so that one
// binary runs everywhere and uses the widest lanes the machine has. This file
// is compiled with -fno-math-errno (CMakeLists.txt): sqrt then has a vector
// instruction instead of a library call that may set errno.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AWJ_PAIR_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define AWJ_PAIR_CLONES
#endif

namespace awj::sph {
namespace {

// (1/r) dW/dr of kernel.hpp without branches, for lanes: both pieces are
// computed and one is selected, and the piece that is not taken may be inf
// (q = 0) without harm. Zero, as in kernel.hpp, from q = 2 on.
// s = 1/h^2 sigma(h), the factor of both pieces.
struct CubicSplineLanes {
  // Monaghan 1992 sect. 2, sigma = 1/(pi h^3): s (-3 + 9/4 q) for q < 1,
  // -3/4 s (2 - q)^2 / q for 1 <= q < 2.
  static double scale(double inverse_h) {
    const double ih2 = inverse_h * inverse_h;
    return ih2 * ih2 * inverse_h / std::numbers::pi;
  }
  static double gradient_factor(double q, double s) {
    const double t = std::max(2.0 - q, 0.0);
    const double inner = s * (-3.0 + 2.25 * q);
    const double outer = -0.75 * s * t * t / q;
    return q < 1.0 ? inner : outer;
  }
  // W itself, sigma = 1/(pi h^3): sigma (1 - 3/2 q^2 + 3/4 q^3) for q < 1,
  // sigma/4 (2 - q)^3 for 1 <= q < 2.
  static double value_scale(double inverse_h) { return inverse_h * inverse_h * inverse_h / std::numbers::pi; }
  static double value(double q, double sigma) {
    const double t = std::max(2.0 - q, 0.0);
    const double inner = sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double outer = 0.25 * sigma * t * t * t;
    return q < 1.0 ? inner : outer;
  }
};

struct WendlandC2Lanes {
  // Dehnen & Aly 2012 Table 1 at support 2h, sigma = 21/(16 pi h^3):
  // -5 s (1 - q/2)^3 for q < 2.
  static double scale(double inverse_h) {
    const double ih2 = inverse_h * inverse_h;
    return ih2 * ih2 * inverse_h * (21.0 / (16.0 * std::numbers::pi));
  }
  static double gradient_factor(double q, double s) {
    const double t = std::max(1.0 - 0.5 * q, 0.0);
    return -5.0 * s * t * t * t;
  }
  // W itself, sigma = 21/(16 pi h^3): sigma (1 - q/2)^4 (2 q + 1) for q < 2.
  static double value_scale(double inverse_h) {
    return inverse_h * inverse_h * inverse_h * (21.0 / (16.0 * std::numbers::pi));
  }
  static double value(double q, double sigma) {
    const double t = std::max(1.0 - 0.5 * q, 0.0);
    const double t2 = t * t;
    return sigma * t2 * t2 * (2.0 * q + 1.0);
  }
};

// One pair's share of particle shifting's C and grad C, V_j W_ij and
// V_j grad W_ij (fk the pair's gradient factor, zero beyond its support, as
// is W; V_j = 0 for a grain): the one arithmetic of both loops below, so
// that a ballistic particle's sums are the pair loop's.
template <class Lanes>
inline __attribute__((always_inline)) void add_concentration_pair(double vj, double q, double sigma, double fk,
                                                                  double dx, double dy, double dz, double& c,
                                                                  double& gx, double& gy, double& gz) {
  c += vj * Lanes::value(q, sigma);
  const double g = vj * fk;
  gx += g * dx;
  gy += g * dy;
  gz += g * dz;
}

template <class Lanes, bool uniform, bool riemann, bool with_concentration>
inline __attribute__((always_inline)) void pair_terms(double h_uniform, const FluidPairFields& f,
                                                      const PairParticle& i, const std::uint32_t* slots,
                                                      std::uint32_t n, PairSums& sums,
                                                      ConcentrationSums* concentration) {
  // Local restrict pointers: with f.x[j] and so on in the loop instead, the
  // 36-step benchmark of docs/performance.md runs about 10 % slower.
  const double* __restrict x = f.x;
  const double* __restrict y = f.y;
  const double* __restrict z = f.z;
  const double* __restrict vx = f.vx;
  const double* __restrict vy = f.vy;
  const double* __restrict vz = f.vz;
  const double* __restrict rho = f.rho;
  const double* __restrict c = f.c;
  const double* __restrict h = f.h;
  const double* __restrict mass = f.mass;
  const double* __restrict p_over_rho2 = f.p_over_rho2;
  const double* __restrict volume = f.volume;
  const double* __restrict material = f.material;
  const double xi = i.x, yi = i.y, zi = i.z, vxi = i.vx, vyi = i.vy, vzi = i.vz;
  const double hi = i.h, rhoi = i.rho, ci = i.c, pri = i.p_over_rho2, mi = i.material;
  const double alpha = i.alpha, beta = i.beta, eta2 = i.eta2, delta_c0 = i.delta_c0;
  const double inverse_h_uniform = 1.0 / h_uniform;
  const double s_uniform = Lanes::scale(inverse_h_uniform), sigma_uniform = Lanes::value_scale(inverse_h_uniform);
  double sum_ax = 0.0, sum_ay = 0.0, sum_az = 0.0, sum_divergence = 0.0, sum_diffusion = 0.0, sum_de = 0.0;
  double largest_mu = 0.0;
  double sum_c = 0.0, sum_cx = 0.0, sum_cy = 0.0, sum_cz = 0.0;
#pragma omp simd reduction(+ : sum_ax, sum_ay, sum_az, sum_divergence, sum_diffusion, sum_de, sum_c, sum_cx, sum_cy, \
                               sum_cz) reduction(max : largest_mu)
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t j = slots[k];
    // dx = x_i - x_j is antisymmetric and r2 symmetric, bitwise.
    const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double hij = uniform ? h_uniform : 0.5 * (hi + h[j]);  // symmetric: + commutes
    const double inverse_h = uniform ? inverse_h_uniform : 1.0 / hij;
    const double s = uniform ? s_uniform : Lanes::scale(inverse_h);
    const double r = std::sqrt(r2);
    const double q = r * inverse_h;
    // grad W_ij = fk * r_ij (kernel.hpp); zero beyond the pair's support.
    const double fk = Lanes::gradient_factor(q, s);
    const double dvx = vxi - vx[j], dvy = vyi - vy[j], dvz = vzi - vz[j];
    const double v_dot_r = dvx * dx + dvy * dy + dvz * dz;
    // mu_ij, Monaghan 1992 sect. 4 (with eq. 4.1); its denominator is shared with delta-SPH.
    const double inverse_r2_eta2 = 1.0 / (r2 + eta2 * hij * hij);
    const double mu = hij * v_dot_r * inverse_r2_eta2;
    const double mj = mass[j];
    // A neighbour of zero mass (a grain) has no pair terms, and no mu_ij.
    largest_mu = std::max(largest_mu, q < 2.0 && mj > 0.0 ? std::abs(mu) : 0.0);
    // Pi_ij, Monaghan 1992 eq. (4.1), mean sound speed and density; for
    // approaching pairs only, selected rather than branched on.
    double pair_f, divergence_ij, work_ij;  // work_ij: what 1/2 m_j takes into de_i
    if constexpr (riemann) {
      // Zhang, Hu & Adams 2017 (riemann_flux.hpp) along e = -r_ij/r: the
      // momentum -2 sum m_j P*/(rho_i rho_j) grad W_ij replaces the pressure
      // and Pi_ij terms, and the continuity and energy take v_i - v* with
      // v* = U* e + the pair's mean tangential velocity, so that
      // (v_i - v*) . grad W_ij = (U_L - U*)(-fk r). P* is symmetric under
      // i <-> j and U* changes sign with e, so momentum and kinetic +
      // internal energy are conserved pairwise, as above.
      const double r_safe = r > 0.0 ? r : 1.0;
      const double u_l = -(vxi * dx + vyi * dy + vzi * dz) / r_safe;
      const double u_r = -(vx[j] * dx + vy[j] * dy + vz[j] * dz) / r_safe;
      const RiemannStar star = riemann_star({pri * rhoi * rhoi, rhoi, ci, u_l, i.hugoniot_slope},
                                            {p_over_rho2[j] * rho[j] * rho[j], rho[j], c[j], u_r, f.hugoniot_slope[j]});
      const double p_star = star.p, u_star = star.u;
      const double flux = 2.0 * p_star / (rhoi * rho[j]);  // symmetric
      pair_f = flux * fk;
      // v_ij' . grad W_ij with v_ij' = 2 (v_i - v*): the continuity's and energy's velocity.
      divergence_ij = 2.0 * (u_l - u_star) * (-fk * r);
      work_ij = flux * divergence_ij;
    } else {
      const double c_ij = 0.5 * (ci + c[j]);
      const double rho_ij = 0.5 * (rhoi + rho[j]);
      const double pi_ij = (-alpha * c_ij * mu + beta * mu * mu) / rho_ij;
      const double viscosity = v_dot_r < 0.0 ? pi_ij : 0.0;
      pair_f = ((pri + p_over_rho2[j]) + viscosity) * fk;  // symmetric
      divergence_ij = fk * v_dot_r;
      work_ij = pair_f * v_dot_r;
    }
    // Momentum, Monaghan 1992 sect. 3, symmetric pressure form plus Pi_ij.
    sum_ax -= mj * pair_f * dx;
    sum_ay -= mj * pair_f * dy;
    sum_az -= mj * pair_f * dz;
    // Continuity, drho_i/dt = rho_i sum_j V_j v_ij.gradW_ij (Monaghan 2005,
    // sect. 4); the caller multiplies by rho_i.
    const double vj = volume[j];
    sum_divergence += vj * divergence_ij;
    // delta-SPH, Molteni & Colagrossi 2009 eq. (5), r_ij = x_i - x_j, within one material:
    // delta c0 h_ij 2 (rho_i - rho_j) (r_ij . grad W_ij)/(r^2 + eta^2 h^2) V_j.
    const double diffusion = delta_c0 * hij * 2.0 * (rhoi - rho[j]) * (fk * r2) * inverse_r2_eta2 * vj;
    sum_diffusion += material[j] == mi ? diffusion : 0.0;
    // Energy, Monaghan 1992 sect. 3-4: 1/2 sum m_j (..+Pi_ij) v_ij.gradW_ij.
    sum_de += 0.5 * mj * work_ij;
    if constexpr (with_concentration) {
      const double sigma = uniform ? sigma_uniform : Lanes::value_scale(inverse_h);
      add_concentration_pair<Lanes>(vj, q, sigma, fk, dx, dy, dz, sum_c, sum_cx, sum_cy, sum_cz);
    }
  }
  if constexpr (with_concentration) {
    concentration->c += sum_c;
    concentration->gx += sum_cx;
    concentration->gy += sum_cy;
    concentration->gz += sum_cz;
  }
  sums.ax += sum_ax;
  sums.ay += sum_ay;
  sums.az += sum_az;
  sums.divergence += sum_divergence;
  sums.diffusion += sum_diffusion;
  sums.de += sum_de;
  sums.mu_max = std::max(sums.mu_max, largest_mu);
}

template <class Lanes, bool uniform>
inline __attribute__((always_inline)) void concentration_terms(double h_uniform, const FluidPairFields& f,
                                                               const PairParticle& i, const std::uint32_t* slots,
                                                               std::uint32_t n, ConcentrationSums& sums) {
  const double* __restrict x = f.x;
  const double* __restrict y = f.y;
  const double* __restrict z = f.z;
  const double* __restrict h = f.h;
  const double* __restrict volume = f.volume;
  const double xi = i.x, yi = i.y, zi = i.z, hi = i.h;
  const double inverse_h_uniform = 1.0 / h_uniform;
  const double s_uniform = Lanes::scale(inverse_h_uniform), sigma_uniform = Lanes::value_scale(inverse_h_uniform);
  double sum_c = 0.0, sum_gx = 0.0, sum_gy = 0.0, sum_gz = 0.0;
#pragma omp simd reduction(+ : sum_c, sum_gx, sum_gy, sum_gz)
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t j = slots[k];
    const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double hij = uniform ? h_uniform : 0.5 * (hi + h[j]);
    const double inverse_h = uniform ? inverse_h_uniform : 1.0 / hij;
    const double s = uniform ? s_uniform : Lanes::scale(inverse_h);
    const double sigma = uniform ? sigma_uniform : Lanes::value_scale(inverse_h);
    const double q = std::sqrt(r2) * inverse_h;
    add_concentration_pair<Lanes>(volume[j], q, sigma, Lanes::gradient_factor(q, s), dx, dy, dz, sum_c, sum_gx,
                                  sum_gy, sum_gz);
  }
  sums.c += sum_c;
  sums.gx += sum_gx;
  sums.gy += sum_gy;
  sums.gz += sum_gz;
}

}  // namespace

AWJ_PAIR_CLONES
void add_concentration_terms(Numerics::Kernel kernel, bool uniform_h, double h_uniform, const FluidPairFields& fields,
                             const PairParticle& i, const std::uint32_t* slots, std::uint32_t n,
                             ConcentrationSums& sums) {
  auto run = [&](auto lanes) {
    using Lanes = decltype(lanes);
    if (uniform_h) concentration_terms<Lanes, true>(h_uniform, fields, i, slots, n, sums);
    else concentration_terms<Lanes, false>(h_uniform, fields, i, slots, n, sums);
  };
  if (kernel == Numerics::Kernel::WendlandC2) run(WendlandC2Lanes{});
  else run(CubicSplineLanes{});
}

AWJ_PAIR_CLONES
void add_fluid_pair_terms(Numerics::Kernel kernel, bool uniform_h, double h_uniform, const FluidPairFields& fields,
                          const PairParticle& i, const std::uint32_t* slots, std::uint32_t n, PairSums& sums,
                          ConcentrationSums* concentration) {
  auto run = [&](auto lanes, auto riemann) {
    using Lanes = decltype(lanes);
    constexpr bool r = decltype(riemann)::value;
    if (concentration) {
      if (uniform_h) pair_terms<Lanes, true, r, true>(h_uniform, fields, i, slots, n, sums, concentration);
      else pair_terms<Lanes, false, r, true>(h_uniform, fields, i, slots, n, sums, concentration);
    } else if (uniform_h) {
      pair_terms<Lanes, true, r, false>(h_uniform, fields, i, slots, n, sums, nullptr);
    } else {
      pair_terms<Lanes, false, r, false>(h_uniform, fields, i, slots, n, sums, nullptr);
    }
  };
  const bool wendland = kernel == Numerics::Kernel::WendlandC2;
  if (wendland && i.riemann) run(WendlandC2Lanes{}, std::true_type{});
  else if (wendland) run(WendlandC2Lanes{}, std::false_type{});
  else if (i.riemann) run(CubicSplineLanes{}, std::true_type{});
  else run(CubicSplineLanes{}, std::false_type{});
}

}  // namespace awj::sph
