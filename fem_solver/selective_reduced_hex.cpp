#include "fem_solver/selective_reduced_hex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fem_solver/johnson_cook.hpp"
#include "fem_solver/parallel.hpp"
#include "fem_solver/element_lanes.hpp"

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

using lanes::LaneJohnsonCook;
using lanes::LaneTensor;
using lanes::Model;
using lanes::W;

// hex_point_gradients for W elements, one per lane: grad N_a at point q in
// nx[q][a][lane], det J in det[q][lane] (not checked here).
struct LanePointGradients {
  double nx[kGaussPoints][8][W], ny[kGaussPoints][8][W], nz[kGaussPoints][8][W];
  double det[kGaussPoints][W];
};

AWJ_LANE_INLINE void hex_point_gradients_lanes(const LaneVectors& p, LanePointGradients& g) {
  for (int q = 0; q < kGaussPoints; ++q) {
    double J[3][3][W] = {};
    for (int a = 0; a < 8; ++a) {
      const double* d = kNatural.d[q][a];
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        J[0][0][l] += p.x[a][l] * d[0], J[0][1][l] += p.x[a][l] * d[1], J[0][2][l] += p.x[a][l] * d[2];
        J[1][0][l] += p.y[a][l] * d[0], J[1][1][l] += p.y[a][l] * d[1], J[1][2][l] += p.y[a][l] * d[2];
        J[2][0][l] += p.z[a][l] * d[0], J[2][1][l] += p.z[a][l] * d[1], J[2][2][l] += p.z[a][l] * d[2];
      }
    }
    double inv[3][3][W];
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const double c00 = J[1][1][l] * J[2][2][l] - J[1][2][l] * J[2][1][l];
      const double c01 = J[1][2][l] * J[2][0][l] - J[1][0][l] * J[2][2][l];
      const double c02 = J[1][0][l] * J[2][1][l] - J[1][1][l] * J[2][0][l];
      const double det = J[0][0][l] * c00 + J[0][1][l] * c01 + J[0][2][l] * c02;
      const double r = 1.0 / det;
      g.det[q][l] = det;
      // inv = adj(J) / det (as hex_point_gradients).
      inv[0][0][l] = c00 * r;
      inv[0][1][l] = (J[0][2][l] * J[2][1][l] - J[0][1][l] * J[2][2][l]) * r;
      inv[0][2][l] = (J[0][1][l] * J[1][2][l] - J[0][2][l] * J[1][1][l]) * r;
      inv[1][0][l] = c01 * r;
      inv[1][1][l] = (J[0][0][l] * J[2][2][l] - J[0][2][l] * J[2][0][l]) * r;
      inv[1][2][l] = (J[0][2][l] * J[1][0][l] - J[0][0][l] * J[1][2][l]) * r;
      inv[2][0][l] = c02 * r;
      inv[2][1][l] = (J[0][1][l] * J[2][0][l] - J[0][0][l] * J[2][1][l]) * r;
      inv[2][2][l] = (J[0][0][l] * J[1][1][l] - J[0][1][l] * J[1][0][l]) * r;
    }
    for (int a = 0; a < 8; ++a) {
      const double* d = kNatural.d[q][a];
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        g.nx[q][a][l] = inv[0][0][l] * d[0] + inv[1][0][l] * d[1] + inv[2][0][l] * d[2];
        g.ny[q][a][l] = inv[0][1][l] * d[0] + inv[1][1][l] * d[1] + inv[2][1][l] * d[2];
        g.nz[q][a][l] = inv[0][2][l] * d[0] + inv[1][2][l] * d[1] + inv[2][2][l] * d[2];
      }
    }
  }
}

// The Gauss points' history of the lanes at one point: in from / out to
// points (index base[l] + q), with the model's stress update between.
template <Model M>
AWJ_LANE_INLINE void point_update_lanes(const ElementLoopInput& in, const double L[3][3][W], const double det[W],
                                        const std::size_t base[W], const bool live[W], int q,
                                        const double failure_scale[W], GaussPointState& gp, LaneTensor& s,
                                        double work[W], double plastic_work[W]) {
  double* const stress[6] = {gp.sxx.data(), gp.syy.data(), gp.szz.data(), gp.sxy.data(), gp.syz.data(), gp.szx.data()};
  double* const back[6] = {gp.bxx.data(), gp.byy.data(), gp.bzz.data(), gp.bxy.data(), gp.byz.data(), gp.bzx.data()};
  LaneTensor alpha;
  LaneJohnsonCook jc;
  double strain[W], point_work[W], point_plastic[W], rate_scale[W];
  for (int l = 0; l < W; ++l) {
    const std::size_t k = base[l] + q;
    for (int c = 0; c < 6; ++c) s.c[c][l] = stress[c][k];
    strain[l] = gp.plastic_strain[k];
    if constexpr (M == Model::Kinematic)
      for (int c = 0; c < 6; ++c) alpha.c[c][l] = back[c][k];
    if constexpr (M == Model::JohnsonCook) {
      jc.temperature[l] = gp.temperature[k];
      jc.damage[l] = gp.damage[k];
      jc.failure_scale[l] = failure_scale[l];
    }
  }
  lanes::cowper_symonds_scale_lanes(in, L, rate_scale);
  lanes::stress_update_lanes<M>(in, L, rate_scale, det, s, alpha, strain, jc, point_work, point_plastic);
  for (int l = 0; l < W; ++l) {
    if (!live[l]) continue;
    const std::size_t k = base[l] + q;
    for (int c = 0; c < 6; ++c) stress[c][k] = s.c[c][l];
    work[l] += point_work[l];
    if constexpr (M == Model::Elastic) continue;
    plastic_work[l] += det[l] * point_plastic[l];
    gp.plastic_strain[k] = strain[l];
    if constexpr (M == Model::Kinematic)
      for (int c = 0; c < 6; ++c) back[c][k] = alpha.c[c][l];
    if constexpr (M == Model::JohnsonCook) {
      gp.temperature[k] = jc.temperature[l];
      gp.damage[k] = jc.damage[l];
    }
  }
}

// The selected elements first .. first + W - 1 (those below count).
AWJ_LANE_CLONES
void selective_reduced_batch(const ElementLoopInput& in, const int* selected, const int* blocks, int count, int first,
                             ElementState& st, GaussPointState& gp, double* force, ElementLoopTotals& t) {
  int elem[W];
  std::size_t base[W];
  bool live[W];
  int live_count = 0;
  for (int l = 0; l < W; ++l) {
    const int k = std::min(first + l, count - 1);  // a short last batch repeats its last element, unused
    elem[l] = selected[k];
    base[l] = static_cast<std::size_t>(blocks ? blocks[k] : k) * kGaussPoints;
    live[l] = first + l < count && st.eroded[elem[l]] == 0;
    live_count += live[l];
  }
  if (live_count == 0) return;

  LaneVectors p, v, mid;
  lanes::gather_corners_lanes(in, elem, p, v, mid);
  LaneVectors mean_mid, mean;
  double volume_mid[W], volume[W];
  hex_volume_gradient_lanes(mid, mean_mid, volume_mid);
  hex_volume_gradient_lanes(p, mean, volume);
  LanePointGradients gm, g;
  hex_point_gradients_lanes(mid, gm);
  hex_point_gradients_lanes(p, g);
  for (int l = 0; l < W; ++l) {
    if (!live[l]) continue;
    bool positive = volume_mid[l] > 0 && volume[l] > 0;
    for (int q = 0; q < kGaussPoints; ++q) positive = positive && gm.det[q][l] > 0 && g.det[q][l] > 0;
    if (positive) continue;
    ++t.inverted;
    t.first_inverted = std::min(t.first_inverted, elem[l]);
    live[l] = false;
    std::fill_n(force + 24 * static_cast<std::size_t>(elem[l]), 24, 0.0);
  }

  // The mean dilatation rate tr L_mean = dV/dt / V at x^{n+1/2}.
  double mean_trace[W] = {};
  for (int a = 0; a < 8; ++a)
#pragma omp simd
    for (int l = 0; l < W; ++l)
      mean_trace[l] += v.x[a][l] * mean_mid.x[a][l] + v.y[a][l] * mean_mid.y[a][l] + v.z[a][l] * mean_mid.z[a][l];
#pragma omp simd
  for (int l = 0; l < W; ++l) mean_trace[l] /= volume_mid[l];

  const bool plastic = in.plastic.enabled, johnson_cook = in.johnson_cook.enabled;
  double failure_scale[W];
  for (int l = 0; l < W; ++l)
    failure_scale[l] = johnson_cook ? failure_strain_scale(in.johnson_cook, st.volume0[elem[l]]) : 1.0;
  double work[W] = {}, plastic_work[W] = {};
  LaneTensor point_stress[kGaussPoints];
  for (int q = 0; q < kGaussPoints; ++q) {
    // L_q' = sum_a v_a (x) grad N_a(q) with the trace of the mean.
    double L[3][3][W] = {};
    for (int a = 0; a < 8; ++a)
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        const double bx = gm.nx[q][a][l], by = gm.ny[q][a][l], bz = gm.nz[q][a][l];
        L[0][0][l] += v.x[a][l] * bx, L[0][1][l] += v.x[a][l] * by, L[0][2][l] += v.x[a][l] * bz;
        L[1][0][l] += v.y[a][l] * bx, L[1][1][l] += v.y[a][l] * by, L[1][2][l] += v.y[a][l] * bz;
        L[2][0][l] += v.z[a][l] * bx, L[2][1][l] += v.z[a][l] * by, L[2][2][l] += v.z[a][l] * bz;
      }
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const double shift = (mean_trace[l] - (L[0][0][l] + L[1][1][l] + L[2][2][l])) / 3.0;
      L[0][0][l] += shift, L[1][1][l] += shift, L[2][2][l] += shift;
    }
    double work_dt[W];
    for (int l = 0; l < W; ++l) work_dt[l] = 0;
    if (plastic)
      point_update_lanes<Model::Kinematic>(in, L, gm.det[q], base, live, q, failure_scale, gp, point_stress[q],
                                           work_dt, plastic_work);
    else if (johnson_cook)
      point_update_lanes<Model::JohnsonCook>(in, L, gm.det[q], base, live, q, failure_scale, gp, point_stress[q],
                                             work_dt, plastic_work);
    else
      point_update_lanes<Model::Elastic>(in, L, gm.det[q], base, live, q, failure_scale, gp, point_stress[q], work_dt,
                                         plastic_work);
    for (int l = 0; l < W; ++l) work[l] += work_dt[l];
  }

  // The element's means weighted by the points' volumes at x^{n+1};
  // erosion on them (as element_loop.cpp).
  double* const stress_of[6] = {st.sxx.data(), st.syy.data(), st.szz.data(),
                                st.sxy.data(), st.syz.data(), st.szx.data()};
  double* const back_of[6] = {st.bxx.data(), st.byy.data(), st.bzz.data(), st.bxy.data(), st.byz.data(), st.bzx.data()};
  const double* const point_back[6] = {gp.bxx.data(), gp.byy.data(), gp.bzz.data(),
                                       gp.bxy.data(), gp.byz.data(), gp.bzx.data()};
  for (int l = 0; l < W; ++l) {
    if (!live[l]) continue;
    const int e = elem[l];
    t.internal_work += work[l];
    t.plastic_work += plastic_work[l];
    st.internal_energy[e] += work[l];
    st.volume[e] = volume[l];
    double s_mean[6] = {}, strain = 0, temperature = 0, damage = 0, b_mean[6] = {};
    for (int q = 0; q < kGaussPoints; ++q) {
      const double w = g.det[q][l] / volume[l];
      const std::size_t k = base[l] + q;
      for (int c = 0; c < 6; ++c) s_mean[c] += w * point_stress[q].c[c][l];
      strain += w * gp.plastic_strain[k];
      temperature += w * gp.temperature[k];
      damage += w * gp.damage[k];
      if (plastic)
        for (int c = 0; c < 6; ++c) b_mean[c] += w * point_back[c][k];
    }
    if (plastic || johnson_cook) st.plastic_strain[e] = strain;
    if (johnson_cook) st.temperature[e] = temperature, st.damage[e] = damage;
    if (plastic)
      for (int c = 0; c < 6; ++c) back_of[c][e] = b_mean[c];
    if (lanes::element_fails(in, e, strain, damage, p, l)) {
      lanes::erode_element(e, st, force, t);
      live[l] = false;
      continue;
    }
    for (int c = 0; c < 6; ++c) stress_of[c][e] = s_mean[c];
  }

  // f_a = - sum_q detJ_q s_q grad N_a(q) - (sum_q detJ_q sigma_m,q / V) dV/dx_a.
  LaneVectors f = {};
  double mean_stress[W] = {};
  for (int q = 0; q < kGaussPoints; ++q) {
    const LaneTensor& s = point_stress[q];
    double dev[6][W], w[W];
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const double m = (s.c[0][l] + s.c[1][l] + s.c[2][l]) / 3.0;
      w[l] = g.det[q][l];
      mean_stress[l] += w[l] * m;
      dev[0][l] = s.c[0][l] - m, dev[1][l] = s.c[1][l] - m, dev[2][l] = s.c[2][l] - m;
      dev[3][l] = s.c[3][l], dev[4][l] = s.c[4][l], dev[5][l] = s.c[5][l];
    }
    for (int a = 0; a < 8; ++a)
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        const double bx = g.nx[q][a][l], by = g.ny[q][a][l], bz = g.nz[q][a][l];
        f.x[a][l] -= w[l] * (dev[0][l] * bx + dev[3][l] * by + dev[5][l] * bz);
        f.y[a][l] -= w[l] * (dev[3][l] * bx + dev[1][l] * by + dev[4][l] * bz);
        f.z[a][l] -= w[l] * (dev[5][l] * bx + dev[4][l] * by + dev[2][l] * bz);
      }
  }
  double area[W];
  hex_max_face_area_lanes(p, area);
  const double scale_over_c = in.time_step_scale / in.wave_speed;
  for (int l = 0; l < W; ++l) {
    if (!live[l]) continue;
    const int e = elem[l];
    const double m = mean_stress[l] / volume[l];
    double* out = force + 24 * static_cast<std::size_t>(e);
    for (int a = 0; a < 8; ++a) {
      out[3 * a] = f.x[a][l] - m * mean.x[a][l];
      out[3 * a + 1] = f.y[a][l] - m * mean.y[a][l];
      out[3 * a + 2] = f.z[a][l] - m * mean.z[a][l];
    }
    // Critical step from L = V / A_max, as the one-point brick.
    const double critical = scale_over_c * volume[l] / area[l];
    st.critical_step[e] = critical;
    t.smallest_step = std::min(t.smallest_step, critical);
  }
}

}  // namespace

bool hex_point_gradients(const HexVectors& p, HexPointGradients& out) {
  // The lane formula with the element in every lane: one formula for both.
  LaneVectors corners;
  for (int a = 0; a < 8; ++a)
    for (int l = 0; l < W; ++l) corners.x[a][l] = p.x[a], corners.y[a][l] = p.y[a], corners.z[a][l] = p.z[a];
  LanePointGradients g;
  hex_point_gradients_lanes(corners, g);
  for (int q = 0; q < kGaussPoints; ++q) {
    if (!(g.det[q][0] > 0)) return false;
    out.det[q] = g.det[q][0];
    for (int a = 0; a < 8; ++a) out.nx[q][a] = g.nx[q][a][0], out.ny[q][a] = g.ny[q][a][0], out.nz[q][a] = g.nz[q][a][0];
  }
  return true;
}

ElementLoopTotals selective_reduced_loop(const ElementLoopInput& in, const int* selected, int count,
                                         ElementState& state, GaussPointState& points, double* force,
                                         const int* blocks) {
  const int batches = (count + W - 1) / W;
  ElementLoopTotals totals;
#pragma omp parallel for reduction(merge_totals : totals) schedule(static) if (count >= kMinParallelLoop / kGaussPoints)
  for (int b = 0; b < batches; ++b) selective_reduced_batch(in, selected, blocks, count, b * W, state, points, force, totals);
  return totals;
}

}  // namespace awj::fem
