// Forces of the nodes-to-surface penalty contact.
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "contact_test_meshes.hpp"
#include "coupler/contact/bilinear_quad.hpp"
#include "coupler/contact/penalty_contact.hpp"

namespace awj::coupler {
namespace {

using testing::add_particle;
using testing::make_grid_surface;
using testing::make_particles_over_grid;

// One flat square face [-1,1]^2 in z = 0, outward normal +z, at rest, so the
// parametric coordinates equal x and y.
SurfaceInterface flat_square_face(double node_mass) {
  SurfaceInterface s;
  const double corner_x[4] = {-1, 1, 1, -1}, corner_y[4] = {-1, -1, 1, 1};
  for (int a = 0; a < 4; ++a) {
    s.x.push_back(corner_x[a]);
    s.y.push_back(corner_y[a]);
    s.z.push_back(0.0);
    s.vx.push_back(0.0);
    s.vy.push_back(0.0);
    s.vz.push_back(0.0);
    s.mass.push_back(node_mass);
  }
  s.faces.push_back({0, 1, 2, 3});
  return s;
}

Eigen::Vector3d particle_force(const ContactResult& r, int i) {
  return {r.particle_fx[i], r.particle_fy[i], r.particle_fz[i]};
}

TEST(PenaltyContact, ParticleAndNodeForcesSumToZeroToRoundOff) {
  // Reference: action = reaction (momentum balance). Tolerance
  // |sum F| <= 1e-12 * sum |F| over particle and node forces.
  std::mt19937 rng(3);
  const SurfaceInterface surface = make_grid_surface(12, 10, 0.1, 0.01, 0.05, 2.0, rng);
  const ParticleInterface particles = make_particles_over_grid(3000, 1.2, 1.0, 0.02, 0.01, 5.0, rng);
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {0.1, 0.5, 0.3}, 1e-5);
  ASSERT_GT(r.active_pairs, 500);

  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double magnitude = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    sum += particle_force(r, static_cast<int>(i));
    magnitude += particle_force(r, static_cast<int>(i)).norm();
  }
  Eigen::Vector3d node_sum = Eigen::Vector3d::Zero();
  for (std::size_t a = 0; a < surface.node_count(); ++a) {
    const Eigen::Vector3d f(r.node_fx[a], r.node_fy[a], r.node_fz[a]);
    node_sum += f;
    magnitude += f.norm();
  }
  EXPECT_LE((sum + node_sum).norm(), 1e-12 * magnitude);
  EXPECT_LE((r.total_force_on_surface - node_sum).norm(), 1e-12 * magnitude);
}

TEST(PenaltyContact, PenaltyForceEqualsStiffnessTimesPenetration) {
  // Reference: F = k delta n with k = s m*/dt^2, m* = min(m_p, node masses)
  // (LS-DYNA SOFT=1 style); energy 1/2 k delta^2. Tolerance 1e-12 relative.
  const double particle_mass = 2e-3, node_mass = 5e-3, radius = 0.05, depth = 1e-3, scale = 0.1, window = 1e-4;
  const SurfaceInterface surface = flat_square_face(node_mass);
  ParticleInterface particles;
  add_particle(particles, {0.2, -0.3, radius - depth}, Eigen::Vector3d::Zero(), particle_mass, radius);

  PenaltyContact contact;
  const double k = scale * particle_mass / (window * window);
  const ContactResult& r = contact.compute(particles, surface, {scale, 0.0, 0.0}, window);
  ASSERT_EQ(r.active_pairs, 1);
  EXPECT_NEAR(r.particle_fz[0], k * depth, 1e-12 * k * depth);
  EXPECT_EQ(r.particle_fx[0], 0.0);
  EXPECT_EQ(r.particle_fy[0], 0.0);
  EXPECT_NEAR(r.normal_force_sum, k * depth, 1e-12 * k * depth);
  EXPECT_NEAR(r.penalty_energy, 0.5 * k * depth * depth, 1e-12 * k * depth * depth);
  EXPECT_NEAR(r.total_force_on_surface.z(), -k * depth, 1e-12 * k * depth);

  const double force_full_window = r.particle_fz[0];
  contact.compute(particles, surface, {scale, 0.0, 0.0}, 0.5 * window);
  EXPECT_NEAR(contact.result().particle_fz[0], 4.0 * force_full_window, 1e-12 * 4.0 * force_full_window);

  // The lighter side sets m*: heavier particle, lighter nodes.
  ParticleInterface heavy = particles;
  heavy.mass[0] = 10.0 * node_mass;
  const double k_nodes = scale * node_mass / (window * window);
  EXPECT_NEAR(contact.compute(heavy, surface, {scale, 0.0, 0.0}, window).particle_fz[0], k_nodes * depth,
              1e-12 * k_nodes * depth);
}

TEST(PenaltyContact, ReactionIsSplitByShapeFunctions) {
  // Reference: node reaction f_a = -N_a(xi_c, eta_c) F (Hallquist, Goudreau
  // & Benson 1985). Tolerance 1e-13 relative to |F|.
  const double xi = 0.3, eta = -0.6, radius = 0.05;
  const SurfaceInterface surface = flat_square_face(1.0);
  ParticleInterface particles;
  add_particle(particles, {xi, eta, radius - 2e-3}, Eigen::Vector3d(0.4, -0.2, -1.0), 0.5, radius);
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {0.1, 0.2, 0.4}, 1e-3);
  ASSERT_EQ(r.active_pairs, 1);
  EXPECT_NEAR(r.particle_xi[0], xi, 1e-14);
  EXPECT_NEAR(r.particle_eta[0], eta, 1e-14);
  const Eigen::Vector3d force = particle_force(r, 0);
  const auto n = bilinear_shape_functions(xi, eta);
  for (int a = 0; a < 4; ++a) {
    const Eigen::Vector3d node_force(r.node_fx[a], r.node_fy[a], r.node_fz[a]);
    EXPECT_LE((node_force + n[a] * force).norm(), 1e-13 * force.norm()) << "node " << a;
  }
}

TEST(PenaltyContact, FrictionNeverExceedsCoulombLimitAndOpposesSlip) {
  // Reference: |f_t| = min(mu f_n, m*|v_t|/dt) and f_t antiparallel to v_t
  // (Coulomb, LS-DYNA Theory Manual contact friction). Tolerance 1e-12 relative.
  const double mu = 0.3, window = 1e-4, radius = 0.05, mass = 1e-3;
  const SurfaceInterface surface = flat_square_face(1.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> in_face(-0.9, 0.9), depth(1e-5, 1e-2), log_speed(-4.0, 2.0),
      angle(0.0, 2.0 * M_PI);
  ParticleInterface particles;
  for (int k = 0; k < 500; ++k) {
    const double speed = std::pow(10.0, log_speed(rng)), direction = angle(rng);
    add_particle(particles, {in_face(rng), in_face(rng), radius - depth(rng)},
                 {speed * std::cos(direction), speed * std::sin(direction), -0.5}, mass, radius);
  }
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {0.1, 0.1, mu}, window);
  ASSERT_EQ(r.active_pairs, 500);
  int capped_by_slip = 0, at_coulomb_limit = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d f = particle_force(r, i);
    const double normal = f.z();
    const Eigen::Vector3d tangential(f.x(), f.y(), 0.0);
    const Eigen::Vector3d slip(particles.vx[i], particles.vy[i], 0.0);
    ASSERT_GT(normal, 0.0);
    EXPECT_LE(tangential.norm(), mu * normal * (1.0 + 1e-12));
    EXPECT_LE(tangential.norm(), mass * slip.norm() / window * (1.0 + 1e-12));
    // Antiparallel: f_t . v_t = -|f_t||v_t|.
    EXPECT_NEAR(tangential.dot(slip), -tangential.norm() * slip.norm(), 1e-12 * tangential.norm() * slip.norm());
    if (tangential.norm() < mu * normal * (1.0 - 1e-9)) ++capped_by_slip;
    else ++at_coulomb_limit;
  }
  EXPECT_GT(capped_by_slip, 10);
  EXPECT_GT(at_coulomb_limit, 10);
}

TEST(PenaltyContact, NoForceWhenSeparated) {
  // Reference: g = (p - x_c).n - r_p >= 0 gives no force; a particle deeper
  // than max(r_p, extent/2) behind the face is outside its slab. Exact zero.
  const double radius = 0.05;
  const SurfaceInterface surface = flat_square_face(1.0);
  ParticleInterface particles;
  add_particle(particles, {0.1, 0.1, radius + 1e-9}, {0.0, 0.0, -10.0}, 1.0, radius);  // just clear
  add_particle(particles, {0.1, 0.1, -1.1}, {0.0, 0.0, 0.0}, 1.0, radius);            // beyond the slab
  add_particle(particles, {1.5, 0.1, 0.0}, {0.0, 0.0, 0.0}, 1.0, radius);             // beside the face
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {0.1, 1.0, 0.5}, 1e-3);
  EXPECT_EQ(r.active_pairs, 0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(particle_force(r, i).norm(), 0.0);
    EXPECT_EQ(r.particle_face[i], -1);
  }
  EXPECT_EQ(r.total_force_on_surface.norm(), 0.0);
  EXPECT_EQ(r.penalty_energy, 0.0);
}

TEST(PenaltyContact, NoAdhesionWithDamping) {
  // Reference: the total normal force k(-g) - c v_n is clipped at >= 0, so a
  // fast-separating particle with large damping is not pulled back. Exact.
  const double radius = 0.05;
  const SurfaceInterface surface = flat_square_face(1.0);
  ParticleInterface particles;
  add_particle(particles, {0.0, 0.2, radius - 1e-4}, {0.0, 0.0, 50.0}, 1.0, radius);
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {0.1, 1.0, 0.0}, 1e-3);
  ASSERT_EQ(r.active_pairs, 1);
  EXPECT_GE(r.particle_fz[0], 0.0);
  EXPECT_EQ(r.particle_fz[0], 0.0);  // k delta = 10 N, c v_n = 2 sqrt(1e5) * 50 N: fully clipped
  EXPECT_GE(r.normal_force_sum, 0.0);

  // Approaching, the same damping adds to the spring force.
  particles.vz[0] = -50.0;
  EXPECT_GT(contact.compute(particles, surface, {0.1, 1.0, 0.0}, 1e-3).particle_fz[0], 0.1 / 1e-6 * 1e-4);
}

TEST(PenaltyContact, StabilityLimitIsTwoOverOmega) {
  // Reference: dt_crit = 2 sqrt(m/k); with k = s m/dt^2 this is dt 2/sqrt(s).
  // Tolerance 1e-14 relative.
  const double mass = 3e-3, window = 1e-5, scale = 0.1;
  const double k = scale * mass / (window * window);
  EXPECT_NEAR(PenaltyContact::stability_limit(mass, k), 2.0 * window / std::sqrt(scale), 1e-14 * window);
}

void expect_rejected_naming(const std::function<void()>& call, const std::string& field) {
  try {
    call();
    ADD_FAILURE() << "expected std::invalid_argument naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(PenaltyContact, InvalidInputThrowsNamingTheField) {
  // Reference: the brief's error contract (std::invalid_argument naming the field).
  const SurfaceInterface surface = flat_square_face(1.0);
  ParticleInterface particles;
  add_particle(particles, {0.0, 0.0, 0.0}, Eigen::Vector3d::Zero(), 1.0, 0.05);
  PenaltyContact contact;

  expect_rejected_naming([&] { contact.compute(particles, surface, {}, 0.0); }, "window");
  expect_rejected_naming([&] { contact.compute(particles, surface, {-1.0, 0.0, 0.0}, 1e-3); }, "penalty_scale");
  expect_rejected_naming([&] { contact.compute(particles, surface, {0.1, -0.1, 0.0}, 1e-3); }, "damping_ratio");
  expect_rejected_naming([&] { contact.compute(particles, surface, {0.1, 0.0, NAN}, 1e-3); }, "friction");

  ParticleInterface short_mass = particles;
  short_mass.mass.clear();
  expect_rejected_naming([&] { contact.compute(short_mass, surface, {}, 1e-3); }, "ParticleInterface.mass");
  ParticleInterface negative_radius = particles;
  negative_radius.radius[0] = -1.0;
  expect_rejected_naming([&] { contact.compute(negative_radius, surface, {}, 1e-3); }, "ParticleInterface.radius[0]");

  SurfaceInterface bad_index = surface;
  bad_index.faces[0][2] = 4;
  expect_rejected_naming([&] { contact.compute(particles, bad_index, {}, 1e-3); }, "SurfaceInterface.faces[0][2]");
  SurfaceInterface collapsed = surface;
  collapsed.faces[0] = {0, 0, 0, 0};
  expect_rejected_naming([&] { contact.compute(particles, collapsed, {}, 1e-3); }, "SurfaceInterface.faces[0]");
  SurfaceInterface zero_mass = surface;
  zero_mass.mass[3] = 0.0;
  expect_rejected_naming([&] { contact.compute(particles, zero_mass, {}, 1e-3); }, "SurfaceInterface.mass[3]");
}

}  // namespace
}  // namespace awj::coupler
