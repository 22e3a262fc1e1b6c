// The vector pair loop against the equations written out pair by pair with
// the kernels of kernel.hpp (Monaghan 1992 momentum, energy and Pi_ij;
// Monaghan 2005 continuity; Molteni & Colagrossi 2009 delta-SPH; the
// particle concentration C and grad C of Lind et al. 2012's shifting, both
// in the pair loop and in the loop of its own that ballistic particles take).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sph_solver/fluid_pair_terms.hpp"
#include "sph_solver/kernel.hpp"

namespace awj::sph {
namespace {

// Round-off only: each sum may differ from the pair-by-pair one by a few ulp
// of the sum of the magnitudes of its terms (lane order, fused multiply-adds).
constexpr double kRoundOff = 1e-13;

struct Neighbours {
  std::vector<double> x, y, z, vx, vy, vz, rho, c, h, mass, p_over_rho2, volume, material;
  FluidPairFields fields() const {
    return {x.data(), y.data(), z.data(), vx.data(), vy.data(), vz.data(), rho.data(), c.data(),
            h.data(), mass.data(), p_over_rho2.data(), volume.data(), material.data()};
  }
};

// The sums and, per sum, the sum of the magnitudes of its terms.
struct Reference {
  PairSums sums, magnitude;
  ConcentrationSums concentration, concentration_magnitude;
};

template <class KernelT>
Reference pair_by_pair(const Neighbours& nb, const PairParticle& i, const std::vector<std::uint32_t>& slots) {
  Reference ref;
  for (const std::uint32_t j : slots) {
    const double dx = i.x - nb.x[j], dy = i.y - nb.y[j], dz = i.z - nb.z[j];
    const double r2 = dx * dx + dy * dy + dz * dz, r = std::sqrt(r2);
    const double hij = 0.5 * (i.h + nb.h[j]);
    if (r >= KernelT::support_factor * hij) continue;
    const double f = KernelT::gradient_factor(r, hij);
    const double v_dot_r = (i.vx - nb.vx[j]) * dx + (i.vy - nb.vy[j]) * dy + (i.vz - nb.vz[j]) * dz;
    const double mu = hij * v_dot_r / (r2 + i.eta2 * hij * hij);
    const double pi_ij =
        v_dot_r < 0.0 ? (-i.alpha * 0.5 * (i.c + nb.c[j]) * mu + i.beta * mu * mu) / (0.5 * (i.rho + nb.rho[j])) : 0.0;
    const double pair = i.p_over_rho2 + nb.p_over_rho2[j] + pi_ij;
    const double terms[] = {-nb.mass[j] * pair * f * dx, -nb.mass[j] * pair * f * dy, -nb.mass[j] * pair * f * dz,
                            nb.volume[j] * f * v_dot_r,
                            nb.material[j] == i.material ? i.delta_c0 * hij * 2.0 * (i.rho - nb.rho[j]) * f * r2 /
                                                               (r2 + i.eta2 * hij * hij) * nb.volume[j]
                                                         : 0.0,
                            0.5 * nb.mass[j] * pair * f * v_dot_r};
    double* sums[] = {&ref.sums.ax, &ref.sums.ay, &ref.sums.az, &ref.sums.divergence, &ref.sums.diffusion, &ref.sums.de};
    double* magnitudes[] = {&ref.magnitude.ax, &ref.magnitude.ay, &ref.magnitude.az, &ref.magnitude.divergence,
                            &ref.magnitude.diffusion, &ref.magnitude.de};
    for (int k = 0; k < 6; ++k) {
      *sums[k] += terms[k];
      *magnitudes[k] += std::abs(terms[k]);
    }
    ref.sums.mu_max = std::max(ref.sums.mu_max, std::abs(mu));
    const double c_terms[] = {nb.volume[j] * KernelT::value(r, hij), nb.volume[j] * f * dx, nb.volume[j] * f * dy,
                              nb.volume[j] * f * dz};
    double* c_sums[] = {&ref.concentration.c, &ref.concentration.gx, &ref.concentration.gy, &ref.concentration.gz};
    double* c_magnitudes[] = {&ref.concentration_magnitude.c, &ref.concentration_magnitude.gx,
                              &ref.concentration_magnitude.gy, &ref.concentration_magnitude.gz};
    for (int k = 0; k < 4; ++k) {
      *c_sums[k] += c_terms[k];
      *c_magnitudes[k] += std::abs(c_terms[k]);
    }
  }
  return ref;
}

// 300 neighbours of a water-like particle (h = 1 mm) in a ball of 2.4 h_max,
// so that some lie beyond their pair's support; two materials; h uniform or
// varying by +-20 %; the list given in two chunks, as the solver drains it.
template <class KernelT>
void expect_lanes_match(Numerics::Kernel kernel, bool uniform_h) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double h0 = 1e-3;
  const std::size_t count = 300;
  Neighbours nb;
  for (auto* field : {&nb.x, &nb.y, &nb.z, &nb.vx, &nb.vy, &nb.vz, &nb.rho, &nb.c, &nb.h, &nb.mass, &nb.p_over_rho2,
                      &nb.volume, &nb.material})
    field->resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    double x, y, z;
    do {
      x = unit(random), y = unit(random), z = unit(random);
    } while (x * x + y * y + z * z > 1.0);
    nb.x[j] = 2.4 * 1.2 * h0 * x;
    nb.y[j] = 2.4 * 1.2 * h0 * y;
    nb.z[j] = 2.4 * 1.2 * h0 * z;
    nb.vx[j] = 30.0 * unit(random);
    nb.vy[j] = 30.0 * unit(random);
    nb.vz[j] = 30.0 * unit(random);
    nb.material[j] = j % 5 == 0 ? 1.0 : 0.0;
    nb.rho[j] = (nb.material[j] == 1.0 ? 4000.0 : 1000.0) * (1.0 + 0.01 * unit(random));
    nb.c[j] = 1480.0 * (1.0 + 0.1 * unit(random));
    nb.h[j] = uniform_h ? h0 : h0 * (1.0 + 0.2 * unit(random));
    nb.mass[j] = nb.rho[j] * 1e-9;
    nb.volume[j] = nb.mass[j] / nb.rho[j];
    nb.p_over_rho2[j] = 1e6 * (1.0 + unit(random)) / (nb.rho[j] * nb.rho[j]);
  }
  const PairParticle i{1e-5, -2e-5, 3e-5, 1.0, -2.0, 0.5, h0, 1003.0, 1500.0, 2e6 / (1003.0 * 1003.0), 0.0,
                       1.0, 0.5, 0.01, 0.1 * 1480.0};
  std::vector<std::uint32_t> slots(count);
  for (std::uint32_t j = 0; j < count; ++j) slots[j] = j;
  PairSums lanes;
  add_fluid_pair_terms(kernel, uniform_h, h0, nb.fields(), i, slots.data(), 171, lanes);
  add_fluid_pair_terms(kernel, uniform_h, h0, nb.fields(), i, slots.data() + 171, count - 171, lanes);
  const Reference ref = pair_by_pair<KernelT>(nb, i, slots);
  ASSERT_GT(ref.magnitude.diffusion, 0.0);
  EXPECT_NEAR(lanes.ax, ref.sums.ax, kRoundOff * ref.magnitude.ax);
  EXPECT_NEAR(lanes.ay, ref.sums.ay, kRoundOff * ref.magnitude.ay);
  EXPECT_NEAR(lanes.az, ref.sums.az, kRoundOff * ref.magnitude.az);
  EXPECT_NEAR(lanes.divergence, ref.sums.divergence, kRoundOff * ref.magnitude.divergence);
  EXPECT_NEAR(lanes.diffusion, ref.sums.diffusion, kRoundOff * ref.magnitude.diffusion);
  EXPECT_NEAR(lanes.de, ref.sums.de, kRoundOff * ref.magnitude.de);
  EXPECT_NEAR(lanes.mu_max, ref.sums.mu_max, kRoundOff * ref.sums.mu_max);

  // With the concentration taken in the same loop the pair sums are those
  // above, and C and grad C the pair-by-pair ones; and so they are from the
  // ballistic particles' loop.
  PairSums with;
  ConcentrationSums fused, alone;
  add_fluid_pair_terms(kernel, uniform_h, h0, nb.fields(), i, slots.data(), 171, with, &fused);
  add_fluid_pair_terms(kernel, uniform_h, h0, nb.fields(), i, slots.data() + 171, count - 171, with, &fused);
  add_concentration_terms(kernel, uniform_h, h0, nb.fields(), i, slots.data(), 171, alone);
  add_concentration_terms(kernel, uniform_h, h0, nb.fields(), i, slots.data() + 171, count - 171, alone);
  EXPECT_NEAR(with.ax, lanes.ax, kRoundOff * ref.magnitude.ax);
  EXPECT_NEAR(with.de, lanes.de, kRoundOff * ref.magnitude.de);
  ASSERT_GT(ref.concentration.c, 0.0);
  for (const ConcentrationSums& got : {fused, alone}) {
    EXPECT_NEAR(got.c, ref.concentration.c, kRoundOff * ref.concentration_magnitude.c);
    EXPECT_NEAR(got.gx, ref.concentration.gx, kRoundOff * ref.concentration_magnitude.gx);
    EXPECT_NEAR(got.gy, ref.concentration.gy, kRoundOff * ref.concentration_magnitude.gy);
    EXPECT_NEAR(got.gz, ref.concentration.gz, kRoundOff * ref.concentration_magnitude.gz);
  }
}

TEST(FluidPairTerms, CubicSplineLanesAreThePairByPairSumsWithOneH) {
  expect_lanes_match<CubicSplineKernel>(Numerics::Kernel::CubicSpline, true);
}
TEST(FluidPairTerms, CubicSplineLanesAreThePairByPairSumsWithVaryingH) {
  expect_lanes_match<CubicSplineKernel>(Numerics::Kernel::CubicSpline, false);
}
TEST(FluidPairTerms, WendlandC2LanesAreThePairByPairSumsWithOneH) {
  expect_lanes_match<WendlandC2Kernel>(Numerics::Kernel::WendlandC2, true);
}
TEST(FluidPairTerms, WendlandC2LanesAreThePairByPairSumsWithVaryingH) {
  expect_lanes_match<WendlandC2Kernel>(Numerics::Kernel::WendlandC2, false);
}

}  // namespace
}  // namespace awj::sph
