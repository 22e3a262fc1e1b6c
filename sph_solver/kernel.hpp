#pragma once
// Smoothing kernel. Header-only on purpose: these functions sit in the
// innermost neighbour loop and must inline.

#include <numbers>

namespace awj::sph {

/// Cubic B-spline kernel in 3-D (Monaghan & Lattanzio 1985, A&A 149:135;
/// Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543, sect. 2), q = r/h:
///   W(r,h) = sigma (1 - 3/2 q^2 + 3/4 q^3)   0 <= q < 1
///          = sigma 1/4 (2 - q)^3             1 <= q < 2
///          = 0                               q >= 2,     sigma = 1/(pi h^3).
/// Gradient: grad_i W(r_ij) = dW/dr * r_ij / r  (r_ij = x_i - x_j).
struct CubicSplineKernel {
  static constexpr double support_factor = 2.0;  ///< support radius = 2h

  static constexpr double sigma(double h) { return 1.0 / (std::numbers::pi * h * h * h); }

  static double value(double r, double h) {
    const double q = r / h;
    if (q < 1.0) return sigma(h) * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return sigma(h) * 0.25 * t * t * t;
    }
    return 0.0;
  }

  /// dW/dr: analytic derivative of W above.
  static double derivative(double r, double h) {
    const double q = r / h;
    if (q < 1.0) return sigma(h) / h * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * sigma(h) / h * t * t;
    }
    return 0.0;
  }

  /// (1/r) dW/dr, finite at r = 0 (the q<1 branch divides the q out
  /// analytically), so grad W = gradient_factor * r_vec without a 0/0.
  static double gradient_factor(double r, double h) {
    const double q = r / h;
    const double s = sigma(h) / (h * h);
    if (q < 1.0) return s * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * s * t * t / q;
    }
    return 0.0;
  }
};

/// Wendland C2 kernel in 3-D (Wendland 1995, Adv. Comput. Math. 4:389;
/// Dehnen & Aly 2012, MNRAS 425:1068, Table 1, rescaled to support 2h), q = r/h:
///   W(r,h) = sigma (1 - q/2)^4 (2q + 1)   0 <= q < 2
///          = 0                           q >= 2,     sigma = 21/(16 pi h^3).
/// dW/dr = -5 sigma/h q (1 - q/2)^3, so (1/r) dW/dr = -5 sigma/h^2 (1 - q/2)^3.
struct WendlandC2Kernel {
  static constexpr double support_factor = 2.0;  ///< support radius = 2h

  static constexpr double sigma(double h) { return 21.0 / (16.0 * std::numbers::pi * h * h * h); }

  static double value(double r, double h) {
    const double q = r / h;
    if (q < 2.0) {
      const double t = 1.0 - 0.5 * q;
      const double t2 = t * t;
      return sigma(h) * t2 * t2 * (2.0 * q + 1.0);
    }
    return 0.0;
  }

  /// dW/dr: analytic derivative of W above.
  static double derivative(double r, double h) {
    const double q = r / h;
    if (q < 2.0) {
      const double t = 1.0 - 0.5 * q;
      return -5.0 * sigma(h) / h * q * t * t * t;
    }
    return 0.0;
  }

  /// (1/r) dW/dr, finite at r = 0 (the q divides out analytically).
  static double gradient_factor(double r, double h) {
    const double q = r / h;
    if (q < 2.0) {
      const double t = 1.0 - 0.5 * q;
      return -5.0 * sigma(h) / (h * h) * t * t * t;
    }
    return 0.0;
  }
};

}  // namespace awj::sph
