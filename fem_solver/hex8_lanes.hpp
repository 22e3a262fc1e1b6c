#pragma once
// The hexahedron geometry of hex8.hpp and the hourglass forces of
// hourglass.hpp for kLanes elements at once, one element per SIMD lane
// (element_loop.cpp). Each formula is the scalar one, term for term and in the
// same order, so that the results agree with it to round-off (bit for bit
// where the compiler does not fuse a multiply and an add).

#include <cmath>

#include "fem_solver/hex8.hpp"
#include "fem_solver/hourglass.hpp"

namespace awj::fem {

// Elements per batch: one AVX-512 register of doubles, two of AVX2.
inline constexpr int kLanes = 8;

// The lane functions are inlined into the batch kernel, which is compiled
// for several instruction sets (element_loop.cpp): one kept out of line
// would run with the baseline's.
#if defined(__GNUC__)
#define AWJ_LANE_INLINE [[gnu::always_inline]] inline
#else
#define AWJ_LANE_INLINE inline
#endif

// A batch kernel is compiled for AVX-512 and AVX2 besides the baseline and
// picked when the program starts (GCC function multiversioning), so that one
// binary runs everywhere and uses the widest lanes the machine has.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AWJ_LANE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define AWJ_LANE_CLONES
#endif

// Corner vectors of kLanes elements: x[a][lane].
struct LaneVectors {
  double x[8][kLanes], y[8][kLanes], z[8][kLanes];
};

namespace detail {

// The volume tensor of hex8.hpp as the 24 corner pairs (i < j) its triples
// use, and for each triple (a, b, c) in table order the three terms
// dV/dx_a += C P(b, c), dV/dx_b += C P(c, a) = -C P(a, c), dV/dx_c += C P(a, b)
// with P(i, j) = y_i z_j - y_j z_i, sorted by corner: each cross product once
// instead of three times, each corner's nine terms summed in a register.
struct GradientPairs {
  int count = 0;
  int i[28] = {}, j[28] = {};
  // The nine terms of each corner a in table order: pair and sign.
  int uses[8] = {};
  int pair[8][9] = {};
  double sign[8][9] = {};
};

constexpr GradientPairs make_gradient_pairs() {
  GradientPairs t;
  auto index = [&t](int i, int j) {
    for (int k = 0; k < t.count; ++k)
      if (t.i[k] == i && t.j[k] == j) return k;
    t.i[t.count] = i;
    t.j[t.count] = j;
    return t.count++;
  };
  for (const VolumeTensorEntry& e : kVolumeTensor) {
    const int uses[3][3] = {{e.a, e.b, e.c}, {e.b, e.a, e.c}, {e.c, e.a, e.b}};  // target, pair
    const double signs[3] = {1.0 * e.twelfths, -1.0 * e.twelfths, 1.0 * e.twelfths};
    for (int k = 0; k < 3; ++k) {
      const int a = uses[k][0];
      if (t.uses[a] == 9) return GradientPairs{};  // not nine terms per corner: caught below
      t.pair[a][t.uses[a]] = index(uses[k][1], uses[k][2]);
      t.sign[a][t.uses[a]++] = signs[k];
    }
  }
  return t;
}

inline constexpr GradientPairs kGradientPairs = make_gradient_pairs();
static_assert(kGradientPairs.count == 24, "24 distinct corner pairs, nine terms per corner");

}  // namespace detail

// hex_volume_gradient (Flanagan & Belytschko 1981, IJNME 17:679) per lane:
// dV/dx_a = sum_bc C_abc y_b z_c etc. into g, V = sum_a x_a dV/dx_a into volume.
AWJ_LANE_INLINE void hex_volume_gradient_lanes(const LaneVectors& p, LaneVectors& g, double volume[kLanes]) {
  const detail::GradientPairs& t = detail::kGradientPairs;
  double pyz[24][kLanes], pzx[24][kLanes], pxy[24][kLanes];
  for (int k = 0; k < 24; ++k) {
    const int i = t.i[k], j = t.j[k];
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      pyz[k][l] = p.y[i][l] * p.z[j][l] - p.y[j][l] * p.z[i][l];
      pzx[k][l] = p.z[i][l] * p.x[j][l] - p.z[j][l] * p.x[i][l];
      pxy[k][l] = p.x[i][l] * p.y[j][l] - p.x[j][l] * p.y[i][l];
    }
  }
  // Each corner's sum in registers, its terms in the order of the scalar loop.
  constexpr double kTwelfth = 1.0 / 12.0;
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) volume[l] = 0.0;
  for (int a = 0; a < 8; ++a)
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      double bx = 0.0, by = 0.0, bz = 0.0;
      for (int m = 0; m < 9; ++m) {
        const int k = t.pair[a][m];
        const double s = t.sign[a][m];
        bx += s * pyz[k][l];
        by += s * pzx[k][l];
        bz += s * pxy[k][l];
      }
      g.x[a][l] = kTwelfth * bx;
      g.y[a][l] = kTwelfth * by;
      g.z[a][l] = kTwelfth * bz;
      volume[l] += p.x[a][l] * g.x[a][l];
    }
}

// hex_max_face_area per lane: the largest |d1 x d2| / 2 of the six faces
// (one square root per element: sqrt is monotone).
AWJ_LANE_INLINE void hex_max_face_area_lanes(const LaneVectors& p, double area[kLanes]) {
  double largest[kLanes];
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) largest[l] = 0.0;
  for (const auto& f : kHexFace)
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const double d1[3] = {p.x[f[2]][l] - p.x[f[0]][l], p.y[f[2]][l] - p.y[f[0]][l],
                            p.z[f[2]][l] - p.z[f[0]][l]};
      const double d2[3] = {p.x[f[3]][l] - p.x[f[1]][l], p.y[f[3]][l] - p.y[f[1]][l],
                            p.z[f[3]][l] - p.z[f[1]][l]};
      const double n0 = d1[1] * d2[2] - d1[2] * d2[1];
      const double n1 = d1[2] * d2[0] - d1[0] * d2[2];
      const double n2 = d1[0] * d2[1] - d1[1] * d2[0];
      const double squared = n0 * n0 + n1 * n1 + n2 * n2;
      largest[l] = squared > largest[l] ? squared : largest[l];
    }
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) area[l] = 0.5 * std::sqrt(largest[l]);
}

// add_hourglass_forces (Flanagan & Belytschko 1981 viscous hourglass control)
// per lane: adds -kappa q_i gamma_a to force and writes the dissipated power
// kappa |q|^2 summed over the four modes.
AWJ_LANE_INLINE void add_hourglass_forces_lanes(const LaneVectors& p, const LaneVectors& v, const LaneVectors& dvdx,
                                       const double volume[kLanes], const double kappa[kLanes],
                                       LaneVectors& force, double power[kLanes]) {
  double inv_volume[kLanes];
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) {
    inv_volume[l] = 1.0 / volume[l];
    power[l] = 0.0;
  }
  for (int alpha = 0; alpha < 4; ++alpha) {
    const int* base = kHourglassBase[alpha];
    double h[3][kLanes] = {}, gamma[8][kLanes], q[3][kLanes] = {};
    for (int a = 0; a < 8; ++a)
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        h[0][l] += base[a] * p.x[a][l];
        h[1][l] += base[a] * p.y[a][l];
        h[2][l] += base[a] * p.z[a][l];
      }
    for (int a = 0; a < 8; ++a)
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        gamma[a][l] = base[a] - inv_volume[l] * (h[0][l] * dvdx.x[a][l] + h[1][l] * dvdx.y[a][l] +
                                                 h[2][l] * dvdx.z[a][l]);
        q[0][l] += v.x[a][l] * gamma[a][l];
        q[1][l] += v.y[a][l] * gamma[a][l];
        q[2][l] += v.z[a][l] * gamma[a][l];
      }
    for (int a = 0; a < 8; ++a)
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        force.x[a][l] -= kappa[l] * q[0][l] * gamma[a][l];
        force.y[a][l] -= kappa[l] * q[1][l] * gamma[a][l];
        force.z[a][l] -= kappa[l] * q[2][l] * gamma[a][l];
      }
#pragma omp simd
    for (int l = 0; l < kLanes; ++l)
      power[l] += kappa[l] * (q[0][l] * q[0][l] + q[1][l] * q[1][l] + q[2][l] * q[2][l]);
  }
}

}  // namespace awj::fem
