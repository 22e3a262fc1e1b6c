// Uniform-gradient (mean) B matrix of the one-point hexahedron.
// Reference: Flanagan & Belytschko 1981, IJNME 17:679 -- B_a = (1/V) dV/dx_a
// integrates linear fields exactly on any (distorted) hex; sum_a B_a = 0.
// Tolerances: round-off (1e-12 relative).

#include "fem_solver/hex8.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace awj::fem {
namespace {

// Volume by 3x3x3 Gauss-Legendre quadrature of det J (exact for the
// trilinear map, whose Jacobian determinant has degree <= 2 per coordinate).
double gauss_volume(const HexVectors& p) {
  const double point[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double weight[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double volume = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const double q[3] = {point[i], point[j], point[k]};
        double J[3][3] = {};
        for (int a = 0; a < 8; ++a) {
          double dn[3];
          for (int d = 0; d < 3; ++d) {
            dn[d] = kHexCorner[a][d] / 8.0;
            for (int o = 0; o < 3; ++o)
              if (o != d) dn[d] *= 1.0 + kHexCorner[a][o] * q[o];
          }
          const double xa[3] = {p.x[a], p.y[a], p.z[a]};
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) J[r][c] += xa[r] * dn[c];
        }
        const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                           J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        volume += weight[i] * weight[j] * weight[k] * det;
      }
  return volume;
}

TEST(Hex8, UniformGradientBMatrixIsExactForLinearFieldsOnDistortedHex) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const HexVectors p = test::distorted_hex(seed);
    HexGradient g;
    const double volume = hex_volume_gradient(p, g);
    ASSERT_GT(volume, 0);

    EXPECT_NEAR(volume, gauss_volume(p), 1e-12 * volume);

    // sum_a B_a = 0 (partition of unity); scale |B_a| ~ V / h.
    const double b_scale = volume / 1e-3;
    double sum[3] = {0, 0, 0};
    for (int a = 0; a < 8; ++a) {
      sum[0] += g.bx[a];
      sum[1] += g.by[a];
      sum[2] += g.bz[a];
    }
    for (double s : sum) EXPECT_NEAR(s, 0.0, 1e-14 * b_scale);

    // v = G x + v0 gives L = sum_a v_a (x) b_a = G exactly.
    const double G[3][3] = {{120.0, -35.0, 7.0}, {12.0, -80.0, 44.0}, {-9.0, 61.0, 25.0}};
    const double v0[3] = {3.0, -2.0, 5.0};
    double L[3][3] = {};
    for (int a = 0; a < 8; ++a) {
      const double xa[3] = {p.x[a], p.y[a], p.z[a]};
      const double ba[3] = {g.bx[a] / volume, g.by[a] / volume, g.bz[a] / volume};
      for (int i = 0; i < 3; ++i) {
        const double va = v0[i] + G[i][0] * xa[0] + G[i][1] * xa[1] + G[i][2] * xa[2];
        for (int j = 0; j < 3; ++j) L[i][j] += va * ba[j];
      }
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(L[i][j], G[i][j], 1e-12 * 120.0) << i << j;
  }
}

// C_abc = int gradN_a . (gradN_b x gradN_c) dxi re-derived by 2x2x2 Gauss
// quadrature (exact: degree <= 2 per coordinate); the table is in 1/12 units.
TEST(Hex8, VolumeTensorTableMatchesGaussQuadratureOfTripleProduct) {
  const double g = 1.0 / std::sqrt(3.0);
  double c[8][8][8] = {};
  for (int qi = 0; qi < 8; ++qi) {
    const double q[3] = {(qi & 1) ? g : -g, (qi & 2) ? g : -g, (qi & 4) ? g : -g};
    double grad[8][3];
    for (int a = 0; a < 8; ++a) {
      const double s[3] = {1 + kHexCorner[a][0] * q[0], 1 + kHexCorner[a][1] * q[1],
                           1 + kHexCorner[a][2] * q[2]};
      grad[a][0] = kHexCorner[a][0] * s[1] * s[2] / 8;
      grad[a][1] = kHexCorner[a][1] * s[0] * s[2] / 8;
      grad[a][2] = kHexCorner[a][2] * s[0] * s[1] / 8;
    }
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b)
        for (int d = 0; d < 8; ++d)
          c[a][b][d] += grad[a][0] * (grad[b][1] * grad[d][2] - grad[b][2] * grad[d][1]) +
                        grad[a][1] * (grad[b][2] * grad[d][0] - grad[b][0] * grad[d][2]) +
                        grad[a][2] * (grad[b][0] * grad[d][1] - grad[b][1] * grad[d][0]);
  }
  double table[8][8][8] = {};
  for (const auto& e : kVolumeTensor) {
    const double v = e.twelfths / 12.0;
    table[e.a][e.b][e.c] = table[e.b][e.c][e.a] = table[e.c][e.a][e.b] = v;
    table[e.b][e.a][e.c] = table[e.a][e.c][e.b] = table[e.c][e.b][e.a] = -v;
  }
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      for (int d = 0; d < 8; ++d) EXPECT_NEAR(c[a][b][d], table[a][b][d], 1e-15) << a << b << d;
}

TEST(Hex8, BoxVolumeAndLargestFaceAreaAreExact) {
  HexVectors p;
  for (int a = 0; a < 8; ++a) {
    p.x[a] = 0.5 * (kHexCorner[a][0] + 1);
    p.y[a] = 0.5 * (kHexCorner[a][1] + 1);
    p.z[a] = 2.0 * (kHexCorner[a][2] + 1);  // 1 x 1 x 4 box: largest face 1 x 4
  }
  EXPECT_DOUBLE_EQ(hex_max_face_area(p), 4.0);
  EXPECT_DOUBLE_EQ(hex_volume(p), 4.0);
}

}  // namespace
}  // namespace awj::fem
