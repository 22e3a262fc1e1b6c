#pragma once
// Geometry of the trilinear 8-node hexahedron with one-point (mean) quadrature.

#include <array>

namespace awj::fem {

// Natural coordinates (xi, eta, zeta) of the local corners.
inline constexpr int kHexCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                         {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

// The six faces as local corner lists, counter-clockwise seen from outside
// (normal (x2-x0) x (x3-x1) points out of the element).
inline constexpr int kHexFace[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                       {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

// Trilinear volume as a trilinear form of the corner coordinates (Flanagan &
// Belytschko 1981, IJNME 17:679, uniform-gradient element):
// V = sum_abc x_a y_b z_c C_abc, C_abc = int_[-1,1]^3 gradN_a . (gradN_b x gradN_c) dxi.
// C is fully antisymmetric and its nonzeros are +-1/12; one entry per
// unordered triple a<b<c, value in units of 1/12. (Tabulated from 2x2x2
// Gauss quadrature, which is exact here; the test suite re-derives it.)
struct VolumeTensorEntry {
  int a, b, c, twelfths;
};
inline constexpr VolumeTensorEntry kVolumeTensor[24] = {
    {0, 1, 2, -1}, {0, 1, 3, -1}, {0, 1, 4, 1}, {0, 1, 5, 1},  {0, 2, 3, -1}, {0, 3, 4, -1},
    {0, 3, 7, -1}, {0, 4, 5, -1}, {0, 4, 7, 1}, {1, 2, 3, -1}, {1, 2, 5, 1},  {1, 2, 6, 1},
    {1, 4, 5, -1}, {1, 5, 6, -1}, {2, 3, 6, 1}, {2, 3, 7, 1},  {2, 5, 6, -1}, {2, 6, 7, -1},
    {3, 4, 7, 1},  {3, 6, 7, -1}, {4, 5, 6, 1}, {4, 5, 7, 1},  {4, 6, 7, 1},  {5, 6, 7, 1}};

// Corner coordinates / velocities of one element, gathered from the nodes.
struct HexVectors {
  double x[8], y[8], z[8];
};

// Volume derivatives dV/dx_a, dV/dy_a, dV/dz_a: the Flanagan-Belytschko
// uniform-gradient B matrix times V.
struct HexGradient {
  double bx[8], by[8], bz[8];
};

// Exact trilinear volume and its derivatives with respect to the corner
// coordinates; returns V. B_a = gradient/V is the mean shape-function gradient.
double hex_volume_gradient(const HexVectors& corners, HexGradient& dvdx);

// Volume only (same exact formula).
double hex_volume(const HexVectors& corners);

// Largest face area, a warped quad's area taken as |d1 x d2| / 2.
double hex_max_face_area(const HexVectors& corners);

}  // namespace awj::fem
