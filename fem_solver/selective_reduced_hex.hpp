#pragma once
// The fully integrated brick: the trilinear hexahedron with selectively
// reduced integration (LS-DYNA ELFORM 2; Hughes 1980, IJNME 15:1413,
// "Generalization of selective integration procedures to anisotropic and
// nonlinear media"): the deviatoric stress at the 2 x 2 x 2 Gauss points,
// each with its own history, and the volumetric strain rate of the element's
// mean dilatation (Nagtegaal, Parks & Rice 1974, CMAME 4:153), so that the
// nearly incompressible plastic flow does not lock. It has no zero-energy
// (hourglass) modes and needs no hourglass control; it costs about eight
// one-point elements.
//
// At each point g the velocity gradient is L_g = sum_a v_a (x) grad N_a(g) on
// the mid-step configuration, its trace replaced by that of the element mean
// (the uniform gradient of hex8.hpp): L_g' = L_g + (tr L_mean - tr L_g) I / 3.
// The stress update is the one-point element's (the Jaumann update, then the
// MAT_003 or the Johnson-Cook return) with L_g'. The internal force at x^{n+1}
// is the virtual power of sigma : D_g' over the points:
//   f_a = - sum_g detJ_g s_g grad N_a(g) - (sum_g detJ_g sigma_m,g / V) dV/dx_a,
// s_g the deviator and sigma_m,g the mean of the point's stress (Gauss weights
// 1, sum_g detJ_g = V exactly for the trilinear map).
//
// The element reports the volume-weighted means of its points' stress,
// plastic strain, temperature and damage; it erodes when the mean plastic
// strain reaches the MAT_003 failure strain or the mean damage reaches 1
// (the principal-strain criterion is the element's, as for the one-point
// brick). On a parallelepiped under a linear velocity field every point sees
// the mean gradient, and the element is the one-point brick without
// hourglass forces to round-off.

#include <utility>
#include <vector>

#include "fem_solver/element_loop.hpp"
#include "fem_solver/hex8.hpp"
#include "fem_solver/state_visit.hpp"

namespace awj::fem {

inline constexpr int kGaussPoints = 8;

// History of the Gauss points of the fully integrated elements, point g of
// the k-th of them at index 8 k + g.
struct GaussPointState {
  std::vector<double> sxx, syy, szz, sxy, syz, szx;  // Cauchy stress (Pa)
  std::vector<double> bxx, byy, bzz, bxy, byz, bzx;  // MAT_003 back stress (Pa)
  std::vector<double> plastic_strain, temperature, damage;
  void resize(int elements, double room_temperature) {
    const auto n = static_cast<std::size_t>(elements) * kGaussPoints;
    for (auto* v : {&sxx, &syy, &szz, &sxy, &syz, &szx, &bxx, &byy, &bzz, &bxy, &byz, &bzx, &plastic_strain, &damage})
      v->assign(n, 0.0);
    temperature.assign(n, room_temperature);
  }
  // Checkpoint and restart (state_visit.hpp): every point's history.
  template <class Visitor>
  void visit_state(Visitor& v) {
    const std::pair<const char*, std::vector<double>*> fields[] = {
        {"sxx", &sxx}, {"syy", &syy}, {"szz", &szz}, {"sxy", &sxy}, {"syz", &syz}, {"szx", &szx},
        {"bxx", &bxx}, {"byy", &byy}, {"bzz", &bzz}, {"bxy", &bxy}, {"byz", &byz}, {"bzx", &bzx},
        {"plastic_strain", &plastic_strain}, {"temperature", &temperature}, {"damage", &damage}};
    for (auto [key, values] : fields) state_visit::same_size(v, key, *values);
  }
};

// Shape-function gradients grad N_a at the 2 x 2 x 2 Gauss points
// (+-1/sqrt(3)) of the element with corners p, and det J there.
struct HexPointGradients {
  double nx[kGaussPoints][8], ny[kGaussPoints][8], nz[kGaussPoints][8];
  double det[kGaussPoints];
};

// Returns false (gradients undefined) if det J <= 0 at a point.
bool hex_point_gradients(const HexVectors& p, HexPointGradients& out);

// The element loop of element_loop.hpp for the elements selected[0 ..
// count - 1] (the others are left alone; in.selected is not used), the k-th
// with the points 8 b .. 8 b + 7, b = blocks[k] (k where blocks is null):
// same inputs, outputs and totals, the hourglass work zero. Threads take
// whole elements; nothing is allocated.
ElementLoopTotals selective_reduced_loop(const ElementLoopInput& in, const int* selected, int count,
                                         ElementState& state, GaussPointState& points, double* force,
                                         const int* blocks = nullptr);

}  // namespace awj::fem
