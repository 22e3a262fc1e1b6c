#pragma once
// The 4-node bilinear master segment: shape functions, tangents, outward
// normal and the closest-point projection of a slave node onto it.
// Node a sits at (xi_a, eta_a) = (-1,-1), (1,-1), (1,1), (-1,1).

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

namespace awj::coupler {

using QuadCorners = std::array<Eigen::Vector3d, 4>;

// How far outside [-1,1]^2 (in parametric units) a projection may lie and
// still count as inside, so a node exactly over a shared edge is never lost
// between the two segments.
inline constexpr double kInsideTolerance = 1e-4;

// N_a = 1/4 (1 + xi_a xi)(1 + eta_a eta)  (LS-DYNA Theory Manual, contact
// chapter, master segment shape functions).
std::array<double, 4> bilinear_shape_functions(double xi, double eta);

// x(xi,eta) = sum_a N_a x_a.
Eigen::Vector3d bilinear_point(const QuadCorners& corners, double xi, double eta);

struct QuadTangents {
  Eigen::Vector3d d_xi;   // x_,xi
  Eigen::Vector3d d_eta;  // x_,eta
};
QuadTangents bilinear_tangents(const QuadCorners& corners, double xi, double eta);

// n = x_,xi x x_,eta / |x_,xi x x_,eta| (Hallquist, Goudreau & Benson 1985,
// CMAME 51:107, eq. for the master segment normal); zero if degenerate.
Eigen::Vector3d bilinear_unit_normal(const QuadCorners& corners, double xi, double eta);

// Largest edge of the axis-aligned bounding box of the four corners.
double bilinear_quad_extent(const QuadCorners& corners);

struct QuadProjection {
  double xi = 0.0, eta = 0.0;  // closest point, clamped to [-1,1]^2
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // x(xi,eta)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward unit normal at the point
  double signed_distance = 0.0;  // (p - point) . normal
  // The unconstrained closest point lies within [-1,1]^2 up to
  // kInsideTolerance (and the normal is defined).
  bool inside = false;
};

// Closest point of p on the bilinear surface over [-1,1]^2: minimises
// |x(xi,eta) - p|^2 by projected Newton iterations with backtracking, which
// stays robust on warped quads where the full Hessian is indefinite
// (Hallquist, Goudreau & Benson 1985, contact point search; LS-DYNA Theory
// Manual, contact chapter, eqs. for xi_c, eta_c).
QuadProjection project_onto_bilinear_quad(const QuadCorners& corners, const Eigen::Vector3d& p);

}  // namespace awj::coupler
