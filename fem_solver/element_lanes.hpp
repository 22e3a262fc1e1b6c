#pragma once
// What the two element loops share, kLanes elements (or material points) at
// once, one per SIMD lane: the gather of the corners at x^{n+1}, their
// velocities v^{n+1/2} and the mid-step configuration, and the stress update
// (the Jaumann update of elastic_material.cpp, then the MAT_003 radial return
// of plastic_kinematic.cpp or the Johnson-Cook return of johnson_cook.cpp,
// term for term and in the same order, so that the results agree with them
// to round-off). Used by the one-point element loop (element_loop.cpp, a
// point per element) and the fully integrated one (selective_reduced_hex.cpp,
// a Gauss point of eight elements); both compile it for several instruction
// sets, so it is inlined (AWJ_LANE_INLINE).

#include <algorithm>
#include <array>
#include <cmath>

#include "fem_solver/element_loop.hpp"
#include "fem_solver/element_state.hpp"
#include "fem_solver/erosion.hpp"
#include "fem_solver/hex8_lanes.hpp"
#include "fem_solver/johnson_cook.hpp"

namespace awj::fem {
namespace lanes {

inline constexpr int W = kLanes;

// Symmetric tensor per lane, xx yy zz xy yz zx.
struct LaneTensor {
  double c[6][W];
};

// The material after the Jaumann update: none, MAT_003 or Johnson-Cook.
enum class Model { Elastic, Kinematic, JohnsonCook };

// Johnson-Cook history per lane besides the plastic strain, and the size
// factor on its failure strain (failure_strain_scale).
struct LaneJohnsonCook {
  double temperature[W], damage[W], failure_scale[W];
};

// The six entries r00 r11 r22 r01 r12 r20 of R = W m - m W for the spin
// w = {{0, wxy, -wzx}, {-wxy, 0, wyz}, {wzx, -wyz, 0}} and a symmetric m
// (xx yy zz xy yz zx): the Jaumann rotation term of elastic_material.cpp and
// plastic_kinematic.cpp, summed over k in the same order.
AWJ_LANE_INLINE void jaumann_rotation(double wxy, double wyz, double wzx, const double m6[6], double r6[6]) {
  const double w[3][3] = {{0, wxy, -wzx}, {-wxy, 0, wyz}, {wzx, -wyz, 0}};
  const double m[3][3] = {{m6[0], m6[3], m6[5]}, {m6[3], m6[1], m6[4]}, {m6[5], m6[4], m6[2]}};
  constexpr int row[6] = {0, 1, 2, 0, 1, 2}, col[6] = {0, 1, 2, 1, 2, 0};
  for (int c = 0; c < 6; ++c) {
    const int i = row[c], j = col[c];
    double sum = 0;
    for (int k = 0; k < 3; ++k) sum += w[i][k] * m[k][j] - m[i][k] * w[k][j];
    r6[c] = sum;
  }
}

// Stress update of each lane: jaumann_update (elastic_material.cpp), then
// for Kinematic the radial return of plastic_kinematic_return, for
// JohnsonCook johnson_cook_return; the stress power at the mid-step stress
// (sigma_old + sigma_new) / 2 times dt V_mid into element_work, the plastic
// work per unit volume into plastic_power.
template <Model M>
AWJ_LANE_INLINE void stress_update_lanes(const ElementLoopInput& in, const double L[3][3][W], const double rate_scale[W],
                                const double volume_mid[W], LaneTensor& s, LaneTensor& alpha,
                                double plastic_strain[W], LaneJohnsonCook& jc, double element_work[W],
                                double plastic_power[W]) {
  const double dt = in.dt;
  const LameConstants lame = in.lame;
  const double two_mu = 2.0 * lame.mu;
  // (No 'omp simd' here: GCC 12 then fails on the small local arrays; its
  // own loop vectorizer takes the loop.)
  for (int l = 0; l < W; ++l) {
    const double dxx = L[0][0][l], dyy = L[1][1][l], dzz = L[2][2][l];
    const double dxy = 0.5 * (L[0][1][l] + L[1][0][l]);
    const double dyz = 0.5 * (L[1][2][l] + L[2][1][l]);
    const double dzx = 0.5 * (L[2][0][l] + L[0][2][l]);
    const double wxy = 0.5 * (L[0][1][l] - L[1][0][l]);
    const double wyz = 0.5 * (L[1][2][l] - L[2][1][l]);
    const double wzx = 0.5 * (L[2][0][l] - L[0][2][l]);
    const double old[6] = {s.c[0][l], s.c[1][l], s.c[2][l], s.c[3][l], s.c[4][l], s.c[5][l]};
    double r[6];
    jaumann_rotation(wxy, wyz, wzx, old, r);
    // Hooke's law in rate form: sigma_dot^J = lambda tr(D) I + 2 mu D.
    const double lambda_trace = lame.lambda * (dxx + dyy + dzz);
    double sn[6] = {old[0] + dt * (lambda_trace + two_mu * dxx + r[0]),
                    old[1] + dt * (lambda_trace + two_mu * dyy + r[1]),
                    old[2] + dt * (lambda_trace + two_mu * dzz + r[2]),
                    old[3] + dt * (two_mu * dxy + r[3]),
                    old[4] + dt * (two_mu * dyz + r[4]),
                    old[5] + dt * (two_mu * dzx + r[5])};
    plastic_power[l] = 0;
    if constexpr (M == Model::JohnsonCook) {
      // The Johnson-Cook return (johnson_cook.cpp), lane by lane: its Newton
      // iteration has no SIMD form.
      JohnsonCookHistory h{plastic_strain[l], jc.temperature[l], jc.damage[l]};
      plastic_power[l] = johnson_cook_return(in.johnson_cook, lame.mu, in.density, dt, jc.failure_scale[l], sn, h);
      plastic_strain[l] = h.plastic_strain;
      jc.temperature[l] = h.temperature;
      jc.damage[l] = h.damage;
    }
    if constexpr (M == Model::Kinematic) {
      // MAT_003 radial return (plastic_kinematic.cpp): rotate the back
      // stress with the same spin, return the relative deviatoric trial
      // stress xi = s - alpha to the yield surface.
      const PlasticKinematic& pk = in.plastic;
      const double G = lame.mu, Ep = in.hardening_modulus;
      double a[6] = {alpha.c[0][l], alpha.c[1][l], alpha.c[2][l], alpha.c[3][l], alpha.c[4][l], alpha.c[5][l]};
      double ra[6];
      jaumann_rotation(wxy, wyz, wzx, a, ra);
      for (int c = 0; c < 6; ++c) a[c] += dt * ra[c];
      const double mean = (sn[0] + sn[1] + sn[2]) / 3.0;
      const double xi[6] = {sn[0] - mean - a[0], sn[1] - mean - a[1], sn[2] - mean - a[2],
                            sn[3] - a[3],        sn[4] - a[4],        sn[5] - a[5]};
      const double xi_norm2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2] +
                              2.0 * (xi[3] * xi[3] + xi[4] * xi[4] + xi[5] * xi[5]);
      const double effective = std::sqrt(1.5 * xi_norm2);
      const double yield = (pk.yield_stress + pk.beta * Ep * plastic_strain[l]) * rate_scale[l];
      const double f = effective - yield;
      const bool yielding = f > 0;
      // d eps_p = f / (3 G + E_p); s_new = s_trial - 2 G d eps_p n;
      // alpha += (1 - beta) (2/3) E_p d eps_p n, n = (3/2) xi / |xi|_eff.
      // (Evaluated in every lane and then selected, so the lanes need no branch.)
      const double deps_trial = f / (3.0 * G + Ep);
      const double deps = yielding ? deps_trial : 0.0;
      const double k_stress_trial = 3.0 * G * deps / effective;
      const double k_alpha_trial = (1.0 - pk.beta) * Ep * deps / effective;
      const double k_stress = yielding ? k_stress_trial : 0.0;
      const double k_alpha = yielding ? k_alpha_trial : 0.0;
      for (int c = 0; c < 6; ++c) {
        sn[c] -= k_stress * xi[c];
        a[c] += k_alpha * xi[c];
      }
      // Plastic work sigma_new : d eps^p, d eps^p = (3/2) deps xi / eff.
      const double mean_new = (sn[0] + sn[1] + sn[2]) / 3.0;
      const double snew[6] = {sn[0] - mean_new, sn[1] - mean_new, sn[2] - mean_new, sn[3], sn[4], sn[5]};
      double work = 0;
      for (int c = 0; c < 6; ++c) work += (c < 3 ? 1.0 : 2.0) * snew[c] * xi[c];
      work *= 1.5 * deps / effective;
      plastic_power[l] = yielding ? work : 0.0;
      plastic_strain[l] += deps;
      for (int c = 0; c < 6; ++c) alpha.c[c][l] = a[c];
    }
    // Stress power per unit volume sigma : D at the mid-step stress.
    const double power = 0.5 * ((old[0] + sn[0]) * dxx + (old[1] + sn[1]) * dyy + (old[2] + sn[2]) * dzz) +
                         ((old[3] + sn[3]) * dxy + (old[4] + sn[4]) * dyz + (old[5] + sn[5]) * dzx);
    element_work[l] = dt * volume_mid[l] * power;
    for (int c = 0; c < 6; ++c) s.c[c][l] = sn[c];
  }
}

// Corners of the elements elem[0 .. W-1]: positions x^{n+1} into p,
// velocities v^{n+1/2} into v, and x^{n+1/2} = x^{n+1} - dt/2 v^{n+1/2} into mid.
AWJ_LANE_INLINE void gather_corners_lanes(const ElementLoopInput& in, const int elem[W], LaneVectors& p,
                                          LaneVectors& v, LaneVectors& mid) {
  for (int l = 0; l < W; ++l) {
    const std::array<int, 8>& element = in.elements[elem[l]];
    for (int a = 0; a < 8; ++a) {
      const int n = element[a];
      p.x[a][l] = in.x[n], p.y[a][l] = in.y[n], p.z[a][l] = in.z[n];
      v.x[a][l] = in.vx[n], v.y[a][l] = in.vy[n], v.z[a][l] = in.vz[n];
    }
  }
  const double dt = in.dt;
  for (int a = 0; a < 8; ++a)
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      mid.x[a][l] = p.x[a][l] - 0.5 * dt * v.x[a][l];
      mid.y[a][l] = p.y[a][l] - 0.5 * dt * v.y[a][l];
      mid.z[a][l] = p.z[a][l] - 0.5 * dt * v.z[a][l];
    }
}

// Whether element e, lane l of the corners p at x^{n+1}, meets a failure
// criterion (erosion.hpp): the MAT_003 failure strain, Johnson-Cook damage 1,
// or the MAT_003 largest principal log strain. plastic_strain and damage are
// the element's (0 where its model has none).
AWJ_LANE_INLINE bool element_fails(const ElementLoopInput& in, int e, double plastic_strain, double damage,
                                   const LaneVectors& p, int l) {
  const bool plastic = in.plastic.enabled;
  if (plastic && in.plastic.failure_strain > 0 && plastic_strain >= in.plastic.failure_strain) return true;
  if (in.johnson_cook.enabled && damage >= 1.0) return true;
  if (!(plastic && in.plastic.failure_principal_strain > 0)) return false;
  HexVectors initial, current;
  for (int a = 0; a < 8; ++a) {
    const int n = in.elements[e][a];
    initial.x[a] = in.x0[n], initial.y[a] = in.y0[n], initial.z[a] = in.z0[n];
    current.x[a] = p.x[a][l], current.y[a] = p.y[a][l], current.z[a] = p.z[a][l];
  }
  return max_principal_log_strain(initial, current) >= in.plastic.failure_principal_strain;
}

// Element e leaves from this step on: flag 2 (Solver::process_erosion()
// makes it 1), stress and force zero, counted in t.
AWJ_LANE_INLINE void erode_element(int e, ElementState& st, double* force, ElementLoopTotals& t) {
  st.eroded[e] = 2;
  ++t.failed;
  for (double* s : {st.sxx.data(), st.syy.data(), st.szz.data(), st.sxy.data(), st.syz.data(), st.szx.data()})
    s[e] = 0.0;
  std::fill_n(force + 24 * static_cast<std::size_t>(e), 24, 0.0);
}

// Cowper-Symonds (MAT_003): the yield stress is scaled by
// 1 + (eps_dot / C)^(1/p), eps_dot = sqrt(2/3 D':D'); 1 when off or for
// Johnson-Cook (apart, as std::pow has no SIMD form).
AWJ_LANE_INLINE void cowper_symonds_scale_lanes(const ElementLoopInput& in, const double L[3][3][W], double rate_scale[W]) {
  for (int l = 0; l < W; ++l) rate_scale[l] = 1.0;
  if (!(in.plastic.enabled && in.plastic.cs_c > 0 && in.plastic.cs_p > 0)) return;
  for (int l = 0; l < W; ++l) {
    const double dxx = L[0][0][l], dyy = L[1][1][l], dzz = L[2][2][l];
    const double dxy = 0.5 * (L[0][1][l] + L[1][0][l]);
    const double dyz = 0.5 * (L[1][2][l] + L[2][1][l]);
    const double dzx = 0.5 * (L[2][0][l] + L[0][2][l]);
    const double dm = (dxx + dyy + dzz) / 3.0;
    const double dd = (dxx - dm) * (dxx - dm) + (dyy - dm) * (dyy - dm) + (dzz - dm) * (dzz - dm) +
                      2.0 * (dxy * dxy + dyz * dyz + dzx * dzx);
    const double rate = std::sqrt(2.0 / 3.0 * dd);
    rate_scale[l] = 1.0 + std::pow(rate / in.plastic.cs_c, 1.0 / in.plastic.cs_p);
  }
}

}  // namespace lanes
}  // namespace awj::fem
