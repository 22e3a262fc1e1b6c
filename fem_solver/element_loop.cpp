#include "fem_solver/element_loop.hpp"

#include <algorithm>
#include <cmath>

#include "fem_solver/erosion.hpp"
#include "fem_solver/hex8_lanes.hpp"
#include "fem_solver/johnson_cook.hpp"
#include "fem_solver/parallel.hpp"

// The batch kernel is compiled for AVX-512 and AVX2 besides the baseline and
// picked when the program starts (GCC function multiversioning), so that one
// binary runs everywhere and uses the widest lanes the machine has.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AWJ_LANE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define AWJ_LANE_CLONES
#endif

namespace awj::fem {
namespace {

constexpr int W = kLanes;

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

// Elements first .. first + W - 1 (those below in.count).
AWJ_LANE_CLONES
void element_batch(const ElementLoopInput& in, ElementState& st, double* force_out, int first, ElementLoopTotals& t) {
  int elem[W];
  bool live[W];
  int live_count = 0;
  for (int l = 0; l < W; ++l) {
    const int e = first + l;
    elem[l] = std::min(e, in.count - 1);  // a short last batch repeats its last element, unused
    live[l] = e < in.count && st.eroded[e] == 0 && (in.skip == nullptr || in.skip[e] == 0);
    live_count += live[l];
  }
  if (live_count == 0) return;  // eroded elements: their force slots stay zero

  LaneVectors p, v, mid;
  for (int l = 0; l < W; ++l) {
    const std::array<int, 8>& element = in.elements[elem[l]];
    for (int a = 0; a < 8; ++a) {
      const int n = element[a];
      p.x[a][l] = in.x[n];
      p.y[a][l] = in.y[n];
      p.z[a][l] = in.z[n];
      v.x[a][l] = in.vx[n];
      v.y[a][l] = in.vy[n];
      v.z[a][l] = in.vz[n];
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
  // Velocity gradient L = sum_a v_a (x) b_a with the uniform-gradient
  // b_a = (1/V) dV/dx_a (Flanagan & Belytschko 1981, IJNME 17:679) at the
  // mid-step configuration x^{n+1/2}: second-order accurate strain increment.
  LaneVectors grad_mid, grad;
  double volume_mid[W], volume[W];
  hex_volume_gradient_lanes(mid, grad_mid, volume_mid);
  hex_volume_gradient_lanes(p, grad, volume);
  for (int l = 0; l < W; ++l) {
    if (!live[l] || (volume_mid[l] > 0 && volume[l] > 0)) continue;
    ++t.inverted;
    t.first_inverted = std::min(t.first_inverted, elem[l]);
    live[l] = false;
    std::fill_n(force_out + 24 * static_cast<std::size_t>(elem[l]), 24, 0.0);
  }

  double L[3][3][W] = {};
  for (int a = 0; a < 8; ++a)
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      L[0][0][l] += v.x[a][l] * grad_mid.x[a][l];
      L[0][1][l] += v.x[a][l] * grad_mid.y[a][l];
      L[0][2][l] += v.x[a][l] * grad_mid.z[a][l];
      L[1][0][l] += v.y[a][l] * grad_mid.x[a][l];
      L[1][1][l] += v.y[a][l] * grad_mid.y[a][l];
      L[1][2][l] += v.y[a][l] * grad_mid.z[a][l];
      L[2][0][l] += v.z[a][l] * grad_mid.x[a][l];
      L[2][1][l] += v.z[a][l] * grad_mid.y[a][l];
      L[2][2][l] += v.z[a][l] * grad_mid.z[a][l];
    }
  for (auto& row : L)
    for (auto& entry : row)
#pragma omp simd
      for (int l = 0; l < W; ++l) entry[l] /= volume_mid[l];

  // Stress update: jaumann_update (elastic_material.cpp), then with
  // material.plastic the radial return of plastic_kinematic_return, with
  // material.johnson_cook johnson_cook_return; the stress power at the
  // mid-step stress (sigma_old + sigma_new) / 2.
  double* const stress_of[6] = {st.sxx.data(), st.syy.data(), st.szz.data(),
                                st.sxy.data(), st.syz.data(), st.szx.data()};
  double* const back_of[6] = {st.bxx.data(), st.byy.data(), st.bzz.data(),
                              st.bxy.data(), st.byz.data(), st.bzx.data()};
  LaneTensor s, alpha;
  LaneJohnsonCook jc;
  double plastic_strain[W], element_work[W], plastic_power[W];
  for (int c = 0; c < 6; ++c)
    for (int l = 0; l < W; ++l) s.c[c][l] = stress_of[c][elem[l]];
  const bool plastic = in.plastic.enabled;
  const bool johnson_cook = in.johnson_cook.enabled;
  if (plastic) {
    for (int c = 0; c < 6; ++c)
      for (int l = 0; l < W; ++l) alpha.c[c][l] = back_of[c][elem[l]];
  }
  if (plastic || johnson_cook)
    for (int l = 0; l < W; ++l) plastic_strain[l] = st.plastic_strain[elem[l]];
  if (johnson_cook)
    for (int l = 0; l < W; ++l) {
      const int e = elem[l];
      jc.temperature[l] = st.temperature[e];
      jc.damage[l] = st.damage[e];
      jc.failure_scale[l] = failure_strain_scale(in.johnson_cook, st.volume0[e]);
    }
  // Cowper-Symonds: the yield stress is scaled by 1 + (eps_dot / C)^(1/p),
  // eps_dot = sqrt(2/3 D':D') (apart, as std::pow has no SIMD form).
  double rate_scale[W];
  for (int l = 0; l < W; ++l) rate_scale[l] = 1.0;
  if (plastic && in.plastic.cs_c > 0 && in.plastic.cs_p > 0)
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
  if (plastic) {
    stress_update_lanes<Model::Kinematic>(in, L, rate_scale, volume_mid, s, alpha, plastic_strain, jc, element_work,
                                          plastic_power);
  } else if (johnson_cook) {
    stress_update_lanes<Model::JohnsonCook>(in, L, rate_scale, volume_mid, s, alpha, plastic_strain, jc, element_work,
                                            plastic_power);
  } else {
    stress_update_lanes<Model::Elastic>(in, L, rate_scale, volume_mid, s, alpha, plastic_strain, jc, element_work,
                                        plastic_power);
  }

  // Erosion (LS-DYNA MAT_003 FS; MXEPS as the largest principal log strain;
  // Johnson-Cook damage D >= 1): a failed element drops out from this step
  // on, force and stress zero.
  bool fails[W] = {};
  const double failure_strain = plastic ? in.plastic.failure_strain : 0.0;
  const double failure_principal = plastic ? in.plastic.failure_principal_strain : 0.0;
  for (int l = 0; l < W; ++l) {
    if (!live[l]) continue;
    const int e = elem[l];
    t.internal_work += element_work[l];
    st.internal_energy[e] += element_work[l];
    st.volume[e] = volume[l];
    if (plastic || johnson_cook) {
      t.plastic_work += volume_mid[l] * plastic_power[l];
      st.plastic_strain[e] = plastic_strain[l];
    }
    if (plastic)
      for (int c = 0; c < 6; ++c) back_of[c][e] = alpha.c[c][l];
    if (johnson_cook) {
      st.temperature[e] = jc.temperature[l];
      st.damage[e] = jc.damage[l];
    }
    fails[l] = (failure_strain > 0 && plastic_strain[l] >= failure_strain) || (johnson_cook && jc.damage[l] >= 1.0);
    if (!fails[l] && failure_principal > 0) {
      HexVectors initial, current;
      for (int a = 0; a < 8; ++a) {
        const int n = in.elements[e][a];
        initial.x[a] = in.x0[n], initial.y[a] = in.y0[n], initial.z[a] = in.z0[n];
        current.x[a] = p.x[a][l], current.y[a] = p.y[a][l], current.z[a] = p.z[a][l];
      }
      fails[l] = max_principal_log_strain(initial, current) >= failure_principal;
    }
    if (fails[l]) {
      st.eroded[e] = 2;  // new this step; Solver::process_erosion() makes it 1
      ++t.failed;
      for (int c = 0; c < 6; ++c) stress_of[c][e] = 0.0;
      std::fill_n(force_out + 24 * static_cast<std::size_t>(e), 24, 0.0);
      live[l] = false;
      continue;
    }
    for (int c = 0; c < 6; ++c) stress_of[c][e] = s.c[c][l];
  }

  // Internal force f_a = -sigma dV/dx_a = -V sigma b_a at x^{n+1}
  // (Flanagan & Belytschko 1981, nodal forces of the mean-stress element),
  // plus the viscous hourglass force.
  LaneVectors f;
  for (int a = 0; a < 8; ++a)
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      f.x[a][l] = -(s.c[0][l] * grad.x[a][l] + s.c[3][l] * grad.y[a][l] + s.c[5][l] * grad.z[a][l]);
      f.y[a][l] = -(s.c[3][l] * grad.x[a][l] + s.c[1][l] * grad.y[a][l] + s.c[4][l] * grad.z[a][l]);
      f.z[a][l] = -(s.c[5][l] * grad.x[a][l] + s.c[4][l] * grad.y[a][l] + s.c[2][l] * grad.z[a][l]);
    }
  // kappa = Q_hg rho c_p V^(2/3) / 4 (hourglass_viscosity, LS-DYNA type 1).
  const double kappa_scale = 0.25 * in.hourglass_coefficient * in.density * in.wave_speed;
  double kappa[W], hourglass_power[W], area[W];
  for (int l = 0; l < W; ++l) kappa[l] = kappa_scale * std::cbrt(volume[l] * volume[l]);
  add_hourglass_forces_lanes(p, v, grad, volume, kappa, f, hourglass_power);
  // Critical step from L = V / A_max (LS-DYNA Theory Manual, solid elements).
  hex_max_face_area_lanes(p, area);
  const double scale_over_c = in.time_step_scale / in.wave_speed;
  for (int l = 0; l < W; ++l) {
    if (!live[l]) continue;
    const int e = elem[l];
    const double element_hourglass = dt * hourglass_power[l];
    t.hourglass_work += element_hourglass;
    st.hourglass_energy[e] += element_hourglass;
    double* out = force_out + 24 * static_cast<std::size_t>(e);
    for (int a = 0; a < 8; ++a) {
      out[3 * a] = f.x[a][l];
      out[3 * a + 1] = f.y[a][l];
      out[3 * a + 2] = f.z[a][l];
    }
    const double critical = scale_over_c * volume[l] / area[l];
    st.critical_step[e] = critical;
    t.smallest_step = std::min(t.smallest_step, critical);
  }
}

}  // namespace

ElementLoopTotals element_loop(const ElementLoopInput& in, ElementState& state, double* force) {
  const int batches = (in.count + W - 1) / W;
  double internal_work = 0, hourglass_work = 0, plastic_work = 0;
  double smallest = std::numeric_limits<double>::infinity();
  int inverted = 0, failed = 0, first_inverted = std::numeric_limits<int>::max();
#pragma omp parallel for reduction(+ : internal_work, hourglass_work, plastic_work, inverted, failed) \
    reduction(min : smallest, first_inverted) schedule(static) if (in.count >= kMinParallelLoop)
  for (int b = 0; b < batches; ++b) {
    ElementLoopTotals t;
    element_batch(in, state, force, b * W, t);
    internal_work += t.internal_work;
    hourglass_work += t.hourglass_work;
    plastic_work += t.plastic_work;
    smallest = std::min(smallest, t.smallest_step);
    inverted += t.inverted;
    first_inverted = std::min(first_inverted, t.first_inverted);
    failed += t.failed;
  }
  ElementLoopTotals totals;
  totals.internal_work = internal_work;
  totals.hourglass_work = hourglass_work;
  totals.plastic_work = plastic_work;
  totals.smallest_step = smallest;
  totals.inverted = inverted;
  totals.first_inverted = first_inverted;
  totals.failed = failed;
  return totals;
}

}  // namespace awj::fem
