#include "fem_solver/selective_reduced_hex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fem_solver/elastic_material.hpp"
#include "fem_solver/erosion.hpp"
#include "fem_solver/johnson_cook.hpp"
#include "fem_solver/parallel.hpp"
#include "fem_solver/plastic_kinematic.hpp"

namespace awj::fem {
namespace {

// dN_a/dxi, dN_a/deta, dN_a/dzeta at the Gauss points, N_a = (1 + xi xi_a)
// (1 + eta eta_a)(1 + zeta zeta_a) / 8, the points at (+-1, +-1, +-1)/sqrt(3)
// in corner order (hex8.hpp's kHexCorner).
struct NaturalGradients {
  double d[kGaussPoints][8][3];
  NaturalGradients() {
    const double g = 1.0 / std::sqrt(3.0);
    for (int q = 0; q < kGaussPoints; ++q) {
      const double xi = g * kHexCorner[q][0], eta = g * kHexCorner[q][1], zeta = g * kHexCorner[q][2];
      for (int a = 0; a < 8; ++a) {
        const double xa = kHexCorner[a][0], ya = kHexCorner[a][1], za = kHexCorner[a][2];
        d[q][a][0] = 0.125 * xa * (1 + eta * ya) * (1 + zeta * za);
        d[q][a][1] = 0.125 * ya * (1 + xi * xa) * (1 + zeta * za);
        d[q][a][2] = 0.125 * za * (1 + xi * xa) * (1 + eta * ya);
      }
    }
  }
};
const NaturalGradients kNatural;

// L_ij = sum_a v_a,i b_a,j with b_a = grad N_a at one point.
void velocity_gradient(const HexVectors& v, const double* bx, const double* by, const double* bz, double L[3][3]) {
  for (int i = 0; i < 3; ++i) L[i][0] = L[i][1] = L[i][2] = 0.0;
  for (int a = 0; a < 8; ++a) {
    const double vel[3] = {v.x[a], v.y[a], v.z[a]}, b[3] = {bx[a], by[a], bz[a]};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) L[i][j] += vel[i] * b[j];
  }
}

// The stress update of one point with velocity gradient L (jaumann_update,
// then the MAT_003 or the Johnson-Cook return, as element_loop.cpp);
// returns the stress power per unit volume at the mid-step stress, the plastic
// power per unit volume in plastic_power.
double point_update(const ElementLoopInput& in, const double L[3][3], double failure_scale, GaussPointState& gp,
                    std::size_t k, double& plastic_power) {
  Stress s{gp.sxx[k], gp.syy[k], gp.szz[k], gp.sxy[k], gp.syz[k], gp.szx[k]};
  const Stress old = s;
  jaumann_update(in.lame, L, in.dt, s);
  plastic_power = 0;
  if (in.plastic.enabled) {
    PlasticHistory h;
    h.alpha[0] = gp.bxx[k], h.alpha[1] = gp.byy[k], h.alpha[2] = gp.bzz[k];
    h.alpha[3] = gp.bxy[k], h.alpha[4] = gp.byz[k], h.alpha[5] = gp.bzx[k];
    h.plastic_strain = gp.plastic_strain[k];
    plastic_power = plastic_kinematic_return(in.plastic, in.lame.mu, in.hardening_modulus, L, in.dt, s, h);
    gp.bxx[k] = h.alpha[0], gp.byy[k] = h.alpha[1], gp.bzz[k] = h.alpha[2];
    gp.bxy[k] = h.alpha[3], gp.byz[k] = h.alpha[4], gp.bzx[k] = h.alpha[5];
    gp.plastic_strain[k] = h.plastic_strain;
  } else if (in.johnson_cook.enabled) {
    double s6[6] = {s.xx, s.yy, s.zz, s.xy, s.yz, s.zx};
    JohnsonCookHistory h{gp.plastic_strain[k], gp.temperature[k], gp.damage[k]};
    plastic_power = johnson_cook_return(in.johnson_cook, in.lame.mu, in.density, in.dt, failure_scale, s6, h);
    s = {s6[0], s6[1], s6[2], s6[3], s6[4], s6[5]};
    gp.plastic_strain[k] = h.plastic_strain;
    gp.temperature[k] = h.temperature;
    gp.damage[k] = h.damage;
  }
  gp.sxx[k] = s.xx, gp.syy[k] = s.yy, gp.szz[k] = s.zz, gp.sxy[k] = s.xy, gp.syz[k] = s.yz, gp.szx[k] = s.zx;
  const double dxy = 0.5 * (L[0][1] + L[1][0]), dyz = 0.5 * (L[1][2] + L[2][1]), dzx = 0.5 * (L[2][0] + L[0][2]);
  return 0.5 * ((old.xx + s.xx) * L[0][0] + (old.yy + s.yy) * L[1][1] + (old.zz + s.zz) * L[2][2]) +
         ((old.xy + s.xy) * dxy + (old.yz + s.yz) * dyz + (old.zx + s.zx) * dzx);
}

void mark_inverted(int e, double* force, ElementLoopTotals& t) {
  ++t.inverted;
  t.first_inverted = std::min(t.first_inverted, e);
  std::fill_n(force + 24 * static_cast<std::size_t>(e), 24, 0.0);
}

void selective_reduced_element(const ElementLoopInput& in, int e, std::size_t base, ElementState& st,
                               GaussPointState& gp, double* force, ElementLoopTotals& t) {
  const double dt = in.dt;
  HexVectors p, v, mid;
  const std::array<int, 8>& element = in.elements[e];
  for (int a = 0; a < 8; ++a) {
    const int n = element[a];
    p.x[a] = in.x[n], p.y[a] = in.y[n], p.z[a] = in.z[n];
    v.x[a] = in.vx[n], v.y[a] = in.vy[n], v.z[a] = in.vz[n];
    mid.x[a] = p.x[a] - 0.5 * dt * v.x[a];
    mid.y[a] = p.y[a] - 0.5 * dt * v.y[a];
    mid.z[a] = p.z[a] - 0.5 * dt * v.z[a];
  }
  HexGradient mean_mid, mean;
  const double volume_mid = hex_volume_gradient(mid, mean_mid);
  const double volume = hex_volume_gradient(p, mean);
  HexPointGradients g_mid, g;
  if (!(volume_mid > 0 && volume > 0) || !hex_point_gradients(mid, g_mid) || !hex_point_gradients(p, g)) {
    mark_inverted(e, force, t);
    return;
  }
  // The mean dilatation rate tr L_mean = dV/dt / V at x^{n+1/2}.
  double mean_trace = 0;
  for (int a = 0; a < 8; ++a)
    mean_trace += v.x[a] * mean_mid.bx[a] + v.y[a] * mean_mid.by[a] + v.z[a] * mean_mid.bz[a];
  mean_trace /= volume_mid;

  const double failure_scale = in.johnson_cook.enabled ? failure_strain_scale(in.johnson_cook, st.volume0[e]) : 1.0;
  double work = 0, plastic_work = 0;
  for (int q = 0; q < kGaussPoints; ++q) {
    double L[3][3];
    velocity_gradient(v, g_mid.nx[q], g_mid.ny[q], g_mid.nz[q], L);
    const double shift = (mean_trace - (L[0][0] + L[1][1] + L[2][2])) / 3.0;
    for (int i = 0; i < 3; ++i) L[i][i] += shift;
    double plastic_power = 0;
    work += dt * g_mid.det[q] * point_update(in, L, failure_scale, gp, base + q, plastic_power);
    plastic_work += g_mid.det[q] * plastic_power;
  }
  t.internal_work += work;
  t.plastic_work += plastic_work;
  st.internal_energy[e] += work;
  st.volume[e] = volume;

  // The element's means, weighted by the points' volumes at x^{n+1}.
  double s_mean[6] = {}, strain = 0, temperature = 0, damage = 0;
  const double* const point_stress[6] = {gp.sxx.data(), gp.syy.data(), gp.szz.data(),
                                         gp.sxy.data(), gp.syz.data(), gp.szx.data()};
  for (int q = 0; q < kGaussPoints; ++q) {
    const double w = g.det[q] / volume;
    for (int c = 0; c < 6; ++c) s_mean[c] += w * point_stress[c][base + q];
    strain += w * gp.plastic_strain[base + q];
    temperature += w * gp.temperature[base + q];
    damage += w * gp.damage[base + q];
  }
  double* const stress_of[6] = {st.sxx.data(), st.syy.data(), st.szz.data(),
                                st.sxy.data(), st.syz.data(), st.szx.data()};
  const bool plastic = in.plastic.enabled, johnson_cook = in.johnson_cook.enabled;
  if (plastic || johnson_cook) st.plastic_strain[e] = strain;
  if (johnson_cook) st.temperature[e] = temperature, st.damage[e] = damage;
  if (plastic) {
    // The back stress for output: the points' volume-weighted mean.
    double* const back_of[6] = {st.bxx.data(), st.byy.data(), st.bzz.data(), st.bxy.data(), st.byz.data(), st.bzx.data()};
    const double* const point_back[6] = {gp.bxx.data(), gp.byy.data(), gp.bzz.data(),
                                         gp.bxy.data(), gp.byz.data(), gp.bzx.data()};
    for (int c = 0; c < 6; ++c) {
      double sum = 0;
      for (int q = 0; q < kGaussPoints; ++q) sum += g.det[q] / volume * point_back[c][base + q];
      back_of[c][e] = sum;
    }
  }

  // Erosion (as element_loop.cpp, on the element's means).
  bool fails = (plastic && in.plastic.failure_strain > 0 && strain >= in.plastic.failure_strain) ||
               (johnson_cook && damage >= 1.0);
  if (!fails && plastic && in.plastic.failure_principal_strain > 0) {
    HexVectors initial;
    for (int a = 0; a < 8; ++a) {
      const int n = element[a];
      initial.x[a] = in.x0[n], initial.y[a] = in.y0[n], initial.z[a] = in.z0[n];
    }
    fails = max_principal_log_strain(initial, p) >= in.plastic.failure_principal_strain;
  }
  if (fails) {
    st.eroded[e] = 2;  // new this step; Solver::process_erosion() makes it 1
    ++t.failed;
    for (int c = 0; c < 6; ++c) stress_of[c][e] = 0.0;
    std::fill_n(force + 24 * static_cast<std::size_t>(e), 24, 0.0);
    return;
  }
  for (int c = 0; c < 6; ++c) stress_of[c][e] = s_mean[c];

  // f_a = - sum_g detJ_g s_g grad N_a(g) - (sum_g detJ_g sigma_m,g / V) dV/dx_a.
  double f[8][3] = {};
  double pressure_volume = 0;  // sum_g detJ_g sigma_m,g
  for (int q = 0; q < kGaussPoints; ++q) {
    const std::size_t k = base + q;
    const double m = (gp.sxx[k] + gp.syy[k] + gp.szz[k]) / 3.0;
    pressure_volume += g.det[q] * m;
    const double sx = gp.sxx[k] - m, sy = gp.syy[k] - m, sz = gp.szz[k] - m;
    const double sxy = gp.sxy[k], syz = gp.syz[k], szx = gp.szx[k];
    const double w = g.det[q];
    for (int a = 0; a < 8; ++a) {
      const double bx = g.nx[q][a], by = g.ny[q][a], bz = g.nz[q][a];
      f[a][0] -= w * (sx * bx + sxy * by + szx * bz);
      f[a][1] -= w * (sxy * bx + sy * by + syz * bz);
      f[a][2] -= w * (szx * bx + syz * by + sz * bz);
    }
  }
  const double mean_stress = pressure_volume / volume;
  double* out = force + 24 * static_cast<std::size_t>(e);
  for (int a = 0; a < 8; ++a) {
    out[3 * a] = f[a][0] - mean_stress * mean.bx[a];
    out[3 * a + 1] = f[a][1] - mean_stress * mean.by[a];
    out[3 * a + 2] = f[a][2] - mean_stress * mean.bz[a];
  }
  // Critical step from L = V / A_max, as the one-point brick.
  const double critical = in.time_step_scale / in.wave_speed * volume / hex_max_face_area(p);
  st.critical_step[e] = critical;
  t.smallest_step = std::min(t.smallest_step, critical);
}

}  // namespace

bool hex_point_gradients(const HexVectors& p, HexPointGradients& out) {
  for (int q = 0; q < kGaussPoints; ++q) {
    // J_ij = dx_i / dxi_j = sum_a x_a,i dN_a/dxi_j.
    double J[3][3] = {};
    for (int a = 0; a < 8; ++a) {
      const double* d = kNatural.d[q][a];
      const double x[3] = {p.x[a], p.y[a], p.z[a]};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) J[i][j] += x[i] * d[j];
    }
    const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                       J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                       J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    if (!(det > 0)) return false;
    // grad N_a = J^{-T} dN_a/dxi; inv = adj(J) / det.
    const double inv[3][3] = {{(J[1][1] * J[2][2] - J[1][2] * J[2][1]) / det, (J[0][2] * J[2][1] - J[0][1] * J[2][2]) / det,
                               (J[0][1] * J[1][2] - J[0][2] * J[1][1]) / det},
                              {(J[1][2] * J[2][0] - J[1][0] * J[2][2]) / det, (J[0][0] * J[2][2] - J[0][2] * J[2][0]) / det,
                               (J[0][2] * J[1][0] - J[0][0] * J[1][2]) / det},
                              {(J[1][0] * J[2][1] - J[1][1] * J[2][0]) / det, (J[0][1] * J[2][0] - J[0][0] * J[2][1]) / det,
                               (J[0][0] * J[1][1] - J[0][1] * J[1][0]) / det}};
    for (int a = 0; a < 8; ++a) {
      const double* d = kNatural.d[q][a];
      // dN_a/dx_i = sum_j (J^{-1})_ji dN_a/dxi_j.
      out.nx[q][a] = inv[0][0] * d[0] + inv[1][0] * d[1] + inv[2][0] * d[2];
      out.ny[q][a] = inv[0][1] * d[0] + inv[1][1] * d[1] + inv[2][1] * d[2];
      out.nz[q][a] = inv[0][2] * d[0] + inv[1][2] * d[1] + inv[2][2] * d[2];
    }
    out.det[q] = det;
  }
  return true;
}

ElementLoopTotals selective_reduced_loop(const ElementLoopInput& in, const int* selected, int count,
                                         ElementState& state, GaussPointState& points, double* force) {
  double internal_work = 0, plastic_work = 0;
  double smallest = std::numeric_limits<double>::infinity();
  int inverted = 0, failed = 0, first_inverted = std::numeric_limits<int>::max();
#pragma omp parallel for reduction(+ : internal_work, plastic_work, inverted, failed) \
    reduction(min : smallest, first_inverted) schedule(static) if (count >= kMinParallelLoop / 8)
  for (int k = 0; k < count; ++k) {
    const int e = selected[k];
    if (state.eroded[e] != 0) continue;
    ElementLoopTotals t;
    selective_reduced_element(in, e, static_cast<std::size_t>(k) * kGaussPoints, state, points, force, t);
    internal_work += t.internal_work;
    plastic_work += t.plastic_work;
    smallest = std::min(smallest, t.smallest_step);
    inverted += t.inverted;
    first_inverted = std::min(first_inverted, t.first_inverted);
    failed += t.failed;
  }
  ElementLoopTotals totals;
  totals.internal_work = internal_work;
  totals.plastic_work = plastic_work;
  totals.smallest_step = smallest;
  totals.inverted = inverted;
  totals.first_inverted = first_inverted;
  totals.failed = failed;
  return totals;
}

}  // namespace awj::fem
