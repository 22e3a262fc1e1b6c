#include "coupler/contact/bilinear_quad.hpp"

#include <algorithm>
#include <cmath>

namespace awj::coupler {
namespace {

// x(xi,eta) = a0 + a1 xi + a2 eta + a3 xi eta: the bilinear map in monomial
// form, so derivatives are one line each (x_,xi = a1 + a3 eta, x_,xi,eta = a3).
struct BilinearCoefficients {
  Eigen::Vector3d a0, a1, a2, a3;

  explicit BilinearCoefficients(const QuadCorners& c)
      : a0(0.25 * (c[0] + c[1] + c[2] + c[3])),
        a1(0.25 * (-c[0] + c[1] + c[2] - c[3])),
        a2(0.25 * (-c[0] - c[1] + c[2] + c[3])),
        a3(0.25 * (c[0] - c[1] + c[2] - c[3])) {}

  Eigen::Vector3d point(double xi, double eta) const { return a0 + a1 * xi + a2 * eta + a3 * (xi * eta); }
  Eigen::Vector3d d_xi(double eta) const { return a1 + a3 * eta; }
  Eigen::Vector3d d_eta(double xi) const { return a2 + a3 * xi; }
};

// Gradient and Hessian of f = 1/2 |x(xi,eta) - p|^2.
struct DistanceDerivatives {
  double g_xi, g_eta;          // r.x_,xi , r.x_,eta with r = x - p
  double h11, h12, h22;        // x_,i . x_,j + r . x_,ij (x_,xi,xi = x_,eta,eta = 0)
};

DistanceDerivatives distance_derivatives(const BilinearCoefficients& q, const Eigen::Vector3d& p, double xi,
                                         double eta) {
  const Eigen::Vector3d r = q.point(xi, eta) - p;
  const Eigen::Vector3d t1 = q.d_xi(eta);
  const Eigen::Vector3d t2 = q.d_eta(xi);
  DistanceDerivatives d{r.dot(t1), r.dot(t2), t1.squaredNorm(), t1.dot(t2) + r.dot(q.a3), t2.squaredNorm()};
  // Far from a warped quad the full Hessian can be indefinite; fall back to
  // the Gauss-Newton Hessian (drop r . x_,xi,eta), which is always positive
  // semi-definite, so every step is a descent direction.
  if (d.h11 * d.h22 - d.h12 * d.h12 <= 1e-12 * d.h11 * d.h22) d.h12 = t1.dot(t2);
  return d;
}

// Solves H s = -g for the free coordinates; a coordinate held at a bound
// whose gradient pushes it further out is fixed (projected Newton).
void newton_step(const DistanceDerivatives& d, bool fix_xi, bool fix_eta, double& s_xi, double& s_eta) {
  s_xi = 0.0;
  s_eta = 0.0;
  if (!fix_xi && !fix_eta) {
    const double det = d.h11 * d.h22 - d.h12 * d.h12;
    if (det > 0.0) {
      s_xi = (-d.g_xi * d.h22 + d.g_eta * d.h12) / det;
      s_eta = (-d.g_eta * d.h11 + d.g_xi * d.h12) / det;
      return;
    }
    // Singular (degenerate) quad: steepest descent scaled by the diagonal.
    if (d.h11 > 0.0) s_xi = -d.g_xi / d.h11;
    if (d.h22 > 0.0) s_eta = -d.g_eta / d.h22;
  } else if (!fix_xi) {
    if (d.h11 > 0.0) s_xi = -d.g_xi / d.h11;
  } else if (!fix_eta) {
    if (d.h22 > 0.0) s_eta = -d.g_eta / d.h22;
  }
}

bool pushed_out(double coordinate, double gradient) {
  return (coordinate >= 1.0 && gradient < 0.0) || (coordinate <= -1.0 && gradient > 0.0);
}

double clamp_unit(double v) { return std::clamp(v, -1.0, 1.0); }

}  // namespace

std::array<double, 4> bilinear_shape_functions(double xi, double eta) {
  // N_a = 1/4 (1 + xi_a xi)(1 + eta_a eta) (LS-DYNA Theory Manual, contact chapter).
  const double xm = 1.0 - xi, xp = 1.0 + xi, em = 1.0 - eta, ep = 1.0 + eta;
  return {0.25 * xm * em, 0.25 * xp * em, 0.25 * xp * ep, 0.25 * xm * ep};
}

Eigen::Vector3d bilinear_point(const QuadCorners& corners, double xi, double eta) {
  const auto n = bilinear_shape_functions(xi, eta);
  return n[0] * corners[0] + n[1] * corners[1] + n[2] * corners[2] + n[3] * corners[3];
}

QuadTangents bilinear_tangents(const QuadCorners& corners, double xi, double eta) {
  const BilinearCoefficients q(corners);
  return {q.d_xi(eta), q.d_eta(xi)};
}

Eigen::Vector3d bilinear_unit_normal(const QuadCorners& corners, double xi, double eta) {
  // n = x_,xi x x_,eta / |x_,xi x x_,eta| (Hallquist, Goudreau & Benson 1985).
  const QuadTangents t = bilinear_tangents(corners, xi, eta);
  const Eigen::Vector3d n = t.d_xi.cross(t.d_eta);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

double bilinear_quad_extent(const QuadCorners& corners) {
  Eigen::Vector3d lo = corners[0], hi = corners[0];
  for (int a = 1; a < 4; ++a) {
    lo = lo.cwiseMin(corners[a]);
    hi = hi.cwiseMax(corners[a]);
  }
  return (hi - lo).maxCoeff();
}

QuadProjection project_onto_bilinear_quad(const QuadCorners& corners, const Eigen::Vector3d& p) {
  // Minimise f(xi,eta) = 1/2 |x(xi,eta) - p|^2 over [-1,1]^2, the contact
  // point definition of Hallquist, Goudreau & Benson 1985 (CMAME 51:107) and
  // the LS-DYNA Theory Manual contact chapter, by projected Newton from the
  // segment centre with a backtracking line search.
  constexpr int kMaxIterations = 30;
  constexpr int kMaxHalvings = 10;
  constexpr double kStepTolerance = 1e-14;
  constexpr double kFullStepBelow = 1e-6;

  const BilinearCoefficients q(corners);
  double xi = 0.0, eta = 0.0;
  double f = 0.5 * (q.point(xi, eta) - p).squaredNorm();
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const DistanceDerivatives d = distance_derivatives(q, p, xi, eta);
    double s_xi, s_eta;
    newton_step(d, pushed_out(xi, d.g_xi), pushed_out(eta, d.g_eta), s_xi, s_eta);
    if (std::abs(s_xi) + std::abs(s_eta) < kStepTolerance) break;

    // Close to the minimum, f changes by less than its round-off, so the
    // line search could not tell a good step: take the full Newton step,
    // which converges quadratically there.
    if (std::abs(s_xi) + std::abs(s_eta) < kFullStepBelow) {
      xi = clamp_unit(xi + s_xi);
      eta = clamp_unit(eta + s_eta);
      f = 0.5 * (q.point(xi, eta) - p).squaredNorm();
      continue;
    }
    bool improved = false;
    double step = 1.0;
    for (int halving = 0; halving < kMaxHalvings; ++halving, step *= 0.5) {
      const double xi_trial = clamp_unit(xi + step * s_xi);
      const double eta_trial = clamp_unit(eta + step * s_eta);
      const double f_trial = 0.5 * (q.point(xi_trial, eta_trial) - p).squaredNorm();
      if (f_trial <= f) {
        improved = std::abs(xi_trial - xi) + std::abs(eta_trial - eta) >= kStepTolerance;
        xi = xi_trial;
        eta = eta_trial;
        f = f_trial;
        break;
      }
    }
    if (!improved) break;  // no descent left
  }

  QuadProjection result;
  result.xi = xi;
  result.eta = eta;
  result.point = q.point(xi, eta);
  const Eigen::Vector3d n = q.d_xi(eta).cross(q.d_eta(xi));
  const double n_length = n.norm();
  if (!(n_length > 0.0)) return result;  // degenerate here: no normal, not inside
  result.normal = n / n_length;
  result.signed_distance = (p - result.point).dot(result.normal);

  // Where the unconstrained minimum would lie: one full Newton step from the
  // clamped point (zero for an interior projection).
  const DistanceDerivatives d = distance_derivatives(q, p, xi, eta);
  double s_xi, s_eta;
  newton_step(d, false, false, s_xi, s_eta);
  const double limit = 1.0 + kInsideTolerance;
  result.inside = std::abs(xi + s_xi) <= limit && std::abs(eta + s_eta) <= limit;
  return result;
}

}  // namespace awj::coupler
