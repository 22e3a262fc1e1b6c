#include "fem_solver/element_loop.hpp"

#include <algorithm>
#include <cmath>

#include "fem_solver/hex8_lanes.hpp"
#include "fem_solver/johnson_cook.hpp"
#include "fem_solver/parallel.hpp"
#include "fem_solver/element_lanes.hpp"

namespace awj::fem {
namespace {

using lanes::LaneJohnsonCook;
using lanes::LaneTensor;
using lanes::Model;
using lanes::W;

// Elements first .. first + W - 1 (those below in.count), or those of
// in.selected at these positions.
AWJ_LANE_CLONES
void element_batch(const ElementLoopInput& in, ElementState& st, double* force_out, int first, ElementLoopTotals& t) {
  int elem[W];
  bool live[W];
  int live_count = 0;
  for (int l = 0; l < W; ++l) {
    const int k = std::min(first + l, in.count - 1);  // a short last batch repeats its last element, unused
    const int e = in.selected ? in.selected[k] : k;
    elem[l] = e;
    live[l] = first + l < in.count && st.eroded[e] == 0 && (in.skip == nullptr || in.skip[e] == 0);
    live_count += live[l];
  }
  if (live_count == 0) return;  // eroded elements: their force slots stay zero

  LaneVectors p, v, mid;
  lanes::gather_corners_lanes(in, elem, p, v, mid);
  const double dt = in.dt;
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
  // Cowper-Symonds rate scaling of the MAT_003 yield stress.
  double rate_scale[W];
  lanes::cowper_symonds_scale_lanes(in, L, rate_scale);
  if (plastic) {
    lanes::stress_update_lanes<Model::Kinematic>(in, L, rate_scale, volume_mid, s, alpha, plastic_strain, jc, element_work,
                                          plastic_power);
  } else if (johnson_cook) {
    lanes::stress_update_lanes<Model::JohnsonCook>(in, L, rate_scale, volume_mid, s, alpha, plastic_strain, jc, element_work,
                                            plastic_power);
  } else {
    lanes::stress_update_lanes<Model::Elastic>(in, L, rate_scale, volume_mid, s, alpha, plastic_strain, jc, element_work,
                                        plastic_power);
  }

  // Erosion (LS-DYNA MAT_003 FS; MXEPS as the largest principal log strain;
  // Johnson-Cook damage D >= 1): a failed element drops out from this step
  // on, force and stress zero.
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
    if (lanes::element_fails(in, e, plastic || johnson_cook ? plastic_strain[l] : 0.0,
                             johnson_cook ? jc.damage[l] : 0.0, p, l)) {
      lanes::erode_element(e, st, force_out, t);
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
  ElementLoopTotals totals;
#pragma omp parallel for reduction(merge_totals : totals) schedule(static) if (in.count >= kMinParallelLoop)
  for (int b = 0; b < batches; ++b) element_batch(in, state, force, b * W, totals);
  return totals;
}

}  // namespace awj::fem
