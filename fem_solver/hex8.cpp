#include "fem_solver/hex8.hpp"

#include <cmath>

namespace awj::fem {

double hex_volume_gradient(const HexVectors& p, HexGradient& g) {
  double bx[8] = {}, by[8] = {}, bz[8] = {};
  // dV/dx_a = sum_bc C_abc y_b z_c, dV/dy_a = sum_bc C_abc z_b x_c,
  // dV/dz_a = sum_bc C_abc x_b y_c (Flanagan & Belytschko 1981, IJNME 17:679:
  // B_ia = (1/V) dV/dx_ia). For a triple (a<b<c) the three cyclic rotations
  // of the indices share the sign of C. Fully unrolled over the constant table.
  for (const VolumeTensorEntry& e : kVolumeTensor) {
    const int a = e.a, b = e.b, c = e.c;
    const double v = e.twelfths;
    bx[a] += v * (p.y[b] * p.z[c] - p.y[c] * p.z[b]);
    bx[b] += v * (p.y[c] * p.z[a] - p.y[a] * p.z[c]);
    bx[c] += v * (p.y[a] * p.z[b] - p.y[b] * p.z[a]);
    by[a] += v * (p.z[b] * p.x[c] - p.z[c] * p.x[b]);
    by[b] += v * (p.z[c] * p.x[a] - p.z[a] * p.x[c]);
    by[c] += v * (p.z[a] * p.x[b] - p.z[b] * p.x[a]);
    bz[a] += v * (p.x[b] * p.y[c] - p.x[c] * p.y[b]);
    bz[b] += v * (p.x[c] * p.y[a] - p.x[a] * p.y[c]);
    bz[c] += v * (p.x[a] * p.y[b] - p.x[b] * p.y[a]);
  }
  constexpr double kTwelfth = 1.0 / 12.0;
  double volume = 0.0;
  for (int a = 0; a < 8; ++a) {
    g.bx[a] = kTwelfth * bx[a];
    g.by[a] = kTwelfth * by[a];
    g.bz[a] = kTwelfth * bz[a];
    // V is linear in the x_a (Euler's theorem for the trilinear form):
    // V = sum_a x_a dV/dx_a.
    volume += p.x[a] * g.bx[a];
  }
  return volume;
}

double hex_volume(const HexVectors& corners) {
  HexGradient g;
  return hex_volume_gradient(corners, g);
}

double hex_max_face_area(const HexVectors& p) {
  double largest = 0.0;
  for (const auto& f : kHexFace) {
    const double d1[3] = {p.x[f[2]] - p.x[f[0]], p.y[f[2]] - p.y[f[0]], p.z[f[2]] - p.z[f[0]]};
    const double d2[3] = {p.x[f[3]] - p.x[f[1]], p.y[f[3]] - p.y[f[1]], p.z[f[3]] - p.z[f[1]]};
    const double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                         d1[0] * d2[1] - d1[1] * d2[0]};
    // Area of a (warped) quad from its diagonals: |d1 x d2| / 2.
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (area > largest) largest = area;
  }
  return largest;
}

}  // namespace awj::fem
