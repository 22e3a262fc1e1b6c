// The spatial hash finds exactly the all-pairs contacts, in linear time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "contact_test_meshes.hpp"
#include "coupler/contact/bilinear_quad.hpp"
#include "coupler/contact/penalty_contact.hpp"

namespace awj::coupler {
namespace {

using testing::add_particle;
using testing::make_grid_surface;
using testing::make_particles_over_grid;

struct ReferenceContact {
  int face = -1;
  double xi = 0.0, eta = 0.0, gap = 0.0;
};

// All-pairs reference of the face selection rule (penalty_contact.cpp):
// every face is projected. A centre behind the surface takes the inside
// projection with the least deep d = (p - x_c).n in [-max(r, extent/2), 0);
// otherwise the nearest point within r over the inside projections with
// d >= 0 and the clamped ones (edges, corners) with d >= 0 (lower index on
// ties); contact when that distance - r < 0.
ReferenceContact brute_force_contact(const SurfaceInterface& s, const Eigen::Vector3d& p, double radius) {
  ReferenceContact behind, front;
  double behind_d = -std::numeric_limits<double>::infinity(), front_d = std::numeric_limits<double>::infinity();
  for (int f = 0; f < static_cast<int>(s.face_count()); ++f) {
    QuadCorners c;
    for (int a = 0; a < 4; ++a) {
      const int node = s.faces[f][a];
      c[a] = {s.x[node], s.y[node], s.z[node]};
    }
    const QuadProjection q = project_onto_bilinear_quad(c, p);
    const double d = q.signed_distance;
    if (q.inside && d < 0.0) {
      if (d >= -std::max(radius, 0.5 * bilinear_quad_extent(c)) && d > behind_d) {
        behind_d = d;
        behind = {f, q.xi, q.eta, d - radius};
      }
      continue;
    }
    if (d < 0.0) continue;
    const double distance = q.inside ? d : (p - q.point).norm();
    if (distance <= radius && distance < front_d) {
      front_d = distance;
      front = {f, q.xi, q.eta, distance - radius};
    }
  }
  ReferenceContact best = behind.face >= 0 ? behind : front;
  if (best.face >= 0 && !(best.gap < 0.0)) best.face = -1;
  return best;
}

TEST(FaceHash, SpatialHashFindsTheSameContactsAsBruteForce) {
  // Reference: brute_force_contact above (all particle-face pairs). The same
  // projection runs on the same data, so the face must match exactly and
  // xi, eta to 1e-14.
  std::mt19937 rng(17);
  const double spacing = 0.1;
  const SurfaceInterface surface = make_grid_surface(30, 30, spacing, 0.02 * spacing, 1.0, 0.0, rng);
  ParticleInterface particles;
  std::uniform_real_distribution<double> across(-0.05, 3.05), height(-0.1, 0.1), radius(0.005, 0.05);
  for (int k = 0; k < 4000; ++k)
    add_particle(particles, {across(rng), across(rng), height(rng)}, Eigen::Vector3d::Zero(), 1.0, radius(rng));

  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {}, 1e-3);
  int reference_pairs = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Eigen::Vector3d p(particles.x[i], particles.y[i], particles.z[i]);
    const ReferenceContact expected = brute_force_contact(surface, p, particles.radius[i]);
    ASSERT_EQ(r.particle_face[i], expected.face) << "particle " << i << " p " << p.transpose() << " r " << particles.radius[i] << " gap " << expected.gap << " xi " << expected.xi << " eta " << expected.eta;
    if (expected.face < 0) continue;
    ++reference_pairs;
    EXPECT_NEAR(r.particle_xi[i], expected.xi, 1e-14);
    EXPECT_NEAR(r.particle_eta[i], expected.eta, 1e-14);
  }
  EXPECT_EQ(r.active_pairs, reference_pairs);
  EXPECT_GT(reference_pairs, 1000);
}

// Timing bounds are for optimised builds; unoptimised Eigen is ~50x slower.
#ifdef NDEBUG
constexpr bool kOptimisedBuild = true;
#else
constexpr bool kOptimisedBuild = false;
#endif

double seconds_for_compute(PenaltyContact& contact, const ParticleInterface& particles,
                           const SurfaceInterface& surface) {
  const auto start = std::chrono::steady_clock::now();
  contact.compute(particles, surface, {0.1, 0.1, 0.2}, 1e-6);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(FaceHash, TwentyThousandParticlesAgainstTenThousandFacesRunWellUnderASecond) {
  // Reference: all-pairs would be 2e8 projections (tens of seconds); the hash
  // needs a few per particle. Generous bound 2 s guards against O(N^2).
  if (!kOptimisedBuild) GTEST_SKIP() << "timing bound applies to optimised (NDEBUG) builds";
  std::mt19937 rng(23);
  const double spacing = 1e-4;
  const SurfaceInterface surface = make_grid_surface(100, 100, spacing, 0.01 * spacing, 1e-6, 1.0, rng);
  const ParticleInterface particles =
      make_particles_over_grid(20000, 100 * spacing, 100 * spacing, 0.3 * spacing, 1e-9, 100.0, rng);
  PenaltyContact contact;
  const double first = seconds_for_compute(contact, particles, surface);
  const double reused = seconds_for_compute(contact, particles, surface);
  std::cout << "[ timing ] 20000 particles x 10000 faces: first " << first * 1e3 << " ms, reused buffers "
            << reused * 1e3 << " ms, " << contact.result().active_pairs << " active pairs\n";
  EXPECT_GT(contact.result().active_pairs, 5000);
  EXPECT_LT(first, 2.0);
  EXPECT_LT(reused, 2.0);
}

TEST(FaceHash, FiveThousandParticlesNearThirtySixHundredFacesTiming) {
  // Reference: the coupler's typical window size; reported, bound 1 s.
  if (!kOptimisedBuild) GTEST_SKIP() << "timing bound applies to optimised (NDEBUG) builds";
  std::mt19937 rng(29);
  const double spacing = 1e-4;
  const SurfaceInterface surface = make_grid_surface(60, 60, spacing, 0.01 * spacing, 1e-6, 1.0, rng);
  const ParticleInterface particles =
      make_particles_over_grid(5000, 60 * spacing, 60 * spacing, 0.3 * spacing, 1e-9, 100.0, rng);
  PenaltyContact contact;
  seconds_for_compute(contact, particles, surface);
  double best = std::numeric_limits<double>::infinity();
  for (int repeat = 0; repeat < 20; ++repeat) best = std::min(best, seconds_for_compute(contact, particles, surface));
  std::cout << "[ timing ] 5000 particles x 3600 faces: best of 20 " << best * 1e3 << " ms, "
            << contact.result().active_pairs << " active pairs\n";
  EXPECT_LT(best, 1.0);
}

}  // namespace
}  // namespace awj::coupler
