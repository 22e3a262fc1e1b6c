// Smoothing kernels (cubic spline, Wendland C2): normalisation and gradient.

#include <gtest/gtest.h>

#include <cmath>

#include "sph_solver/kernel.hpp"

namespace awj::sph {
namespace {

// A kernel must integrate to 1 (Monaghan 1992, ARAA 30:543, sect. 2) and,
// by integration by parts, int x_a dW/dx_b dV = -delta_ab. Midpoint sums on a
// lattice of spacing h/20 over [-2h, 2h]^3 (the whole support) converge far
// below the 1e-3 tolerance for a C^2 kernel; both kernels here are C^2.
template <class Kernel>
void expect_normalised_with_antisymmetric_gradient() {
  const double h = 1.3e-4;
  const int cells = 80;
  const double d = 4.0 * h / cells;
  double integral = 0.0, first_moment_xx = 0.0, first_moment_xy = 0.0;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k) {
        const double x = -2.0 * h + (i + 0.5) * d;
        const double y = -2.0 * h + (j + 0.5) * d;
        const double z = -2.0 * h + (k + 0.5) * d;
        const double r = std::sqrt(x * x + y * y + z * z);
        integral += Kernel::value(r, h) * d * d * d;
        const double f = Kernel::gradient_factor(r, h);
        first_moment_xx += x * (f * x) * d * d * d;
        first_moment_xy += x * (f * y) * d * d * d;
      }
  EXPECT_NEAR(integral, 1.0, 1e-3);
  EXPECT_NEAR(first_moment_xx, -1.0, 1e-3);
  EXPECT_NEAR(first_moment_xy, 0.0, 1e-3);

  // grad W(-r) == -grad W(r) bitwise, and dW/dr matches a central difference
  // of W (step 1e-6 h: error ~1e-10 relative, tolerance 1e-6 relative).
  for (double q = 0.01; q < 2.0; q += 0.037) {
    const double rx = 0.6 * q * h, ry = -0.48 * q * h, rz = 0.64 * q * h;  // |r| = q h
    const double r = std::sqrt(rx * rx + ry * ry + rz * rz);
    const double f = Kernel::gradient_factor(r, h);
    const double r_back = std::sqrt((-rx) * (-rx) + (-ry) * (-ry) + (-rz) * (-rz));
    const double f_back = Kernel::gradient_factor(r_back, h);
    EXPECT_EQ(f_back * (-rx), -(f * rx));
    EXPECT_EQ(f_back * (-ry), -(f * ry));
    EXPECT_EQ(f_back * (-rz), -(f * rz));
    const double step = 1e-6 * h;
    const double numeric = (Kernel::value(r + step, h) - Kernel::value(r - step, h)) / (2.0 * step);
    const double analytic = Kernel::derivative(r, h);
    EXPECT_NEAR(analytic, numeric, 1e-6 * std::abs(analytic) + 1e-9 * Kernel::sigma(h) / h) << "q = " << q;
    EXPECT_NEAR(f * r, analytic, 1e-14 * std::abs(analytic)) << "q = " << q;
  }
  EXPECT_EQ(Kernel::value(2.0 * h, h), 0.0);
  EXPECT_EQ(Kernel::derivative(2.0 * h, h), 0.0);
}

TEST(CubicSplineKernel, CubicSplineKernelIsNormalisedAndGradientIsAntisymmetric) {
  expect_normalised_with_antisymmetric_gradient<CubicSplineKernel>();
}

// Wendland 1995; Dehnen & Aly 2012, MNRAS 425:1068, Table 1, 2h support.
TEST(WendlandC2Kernel, WendlandC2KernelIsNormalisedAndGradientIsAntisymmetric) {
  expect_normalised_with_antisymmetric_gradient<WendlandC2Kernel>();
}

}  // namespace
}  // namespace awj::sph
