// Forces of the nodes-to-surface penalty contact.
#include <cmath>
#include <cstdio>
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
  for (int a = 0; a < 4; ++a) testing::add_node(s, {corner_x[a], corner_y[a], 0.0}, node_mass);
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

// The penalty spring at penetration d with base stiffness k0 and gap
// g = 1.5 r (coupler/contact/penalty_spring.hpp, OpenRadioss TYPE7's
// stiffening): f = k0 d g/(g - d), E = k0 g (g ln(g/(g - d)) - d).
constexpr double kGap = 1.5;  // of the radius
double spring_force(double k0, double radius, double d) { return k0 * d * kGap * radius / (kGap * radius - d); }
double spring_energy(double k0, double radius, double d) {
  const double g = kGap * radius;
  return k0 * g * (g * std::log(g / (g - d)) - d);
}

TEST(PenaltyContact, PenaltyForceIsTheStiffeningSpringOfTheBaseStiffness) {
  // Reference: for a particle at rest, the base stiffness k0 = s m*/dt^2,
  // m* = min(m_p, node masses) (LS-DYNA SOFT=1 style), in the spring above.
  // Tolerance 1e-12 relative.
  const double particle_mass = 2e-3, node_mass = 5e-3, radius = 0.05, depth = 1e-3, scale = 0.1, window = 1e-4;
  const SurfaceInterface surface = flat_square_face(node_mass);
  ParticleInterface particles;
  add_particle(particles, {0.2, -0.3, radius - depth}, Eigen::Vector3d::Zero(), particle_mass, radius);

  PenaltyContact contact;
  const double k = scale * particle_mass / (window * window);
  const double f = spring_force(k, radius, depth), e = spring_energy(k, radius, depth);
  const ContactResult& r = contact.compute(particles, surface, {scale, 0.0, 0.0}, window);
  ASSERT_EQ(r.active_pairs, 1);
  EXPECT_NEAR(r.particle_fz[0], f, 1e-12 * f);
  EXPECT_EQ(r.particle_fx[0], 0.0);
  EXPECT_EQ(r.particle_fy[0], 0.0);
  EXPECT_NEAR(r.normal_force_sum, f, 1e-12 * f);
  EXPECT_NEAR(r.penalty_energy, e, 1e-12 * e);
  EXPECT_NEAR(r.total_force_on_surface.z(), -f, 1e-12 * f);

  // Without ids every window stands alone: a new contact at half the window
  // is four times as stiff, unless the window was halved by the contact's
  // own limits and the reference window is the whole one.
  contact.compute(particles, surface, {scale, 0.0, 0.0}, 0.5 * window);
  EXPECT_NEAR(contact.result().particle_fz[0], 4.0 * f, 1e-12 * 4.0 * f);
  contact.compute(particles, surface, {scale, 0.0, 0.0}, 0.5 * window, window);
  EXPECT_NEAR(contact.result().particle_fz[0], f, 1e-12 * f);

  // The lighter side sets m*: heavier particle, lighter nodes.
  ParticleInterface heavy = particles;
  heavy.mass[0] = 10.0 * node_mass;
  const double f_nodes = spring_force(scale * node_mass / (window * window), radius, depth);
  EXPECT_NEAR(contact.compute(heavy, surface, {scale, 0.0, 0.0}, window).particle_fz[0], f_nodes, 1e-12 * f_nodes);
}

TEST(PenaltyContact, AShorterWindowDoesNotStiffenAContactInProgress) {
  // Reference: a contact followed by its particle's id keeps the stiffness
  // it started with, so the force at the same penetration is the same when
  // the window halves (the last window of a run); a spring stiffened while
  // compressed would release energy it never stored. Tolerance 1e-12.
  const double mass = 2e-3, radius = 0.05, depth = 1e-3, scale = 0.1, window = 1e-4;
  const SurfaceInterface surface = flat_square_face(5e-3);
  ParticleInterface particles;
  add_particle(particles, {0.2, -0.3, radius - depth}, Eigen::Vector3d::Zero(), mass, radius);
  particles.id = {7};
  PenaltyContact contact;
  const double f = contact.compute(particles, surface, {scale, 0.0, 0.0}, window).particle_fz[0];
  EXPECT_NEAR(contact.compute(particles, surface, {scale, 0.0, 0.0}, 0.5 * window).particle_fz[0], f, 1e-12 * f);
  // Once it has left contact, a new contact starts afresh.
  particles.z[0] = 2 * radius;
  EXPECT_EQ(contact.compute(particles, surface, {scale, 0.0, 0.0}, window).active_pairs, 0);
  particles.z[0] = radius - depth;
  EXPECT_NEAR(contact.compute(particles, surface, {scale, 0.0, 0.0}, 0.5 * window).particle_fz[0], 4 * f, 4e-12 * f);
}

// A particle (with an id) moved exactly under the held forces of windows
// chosen as the coupler chooses them: min(the window asked for, the
// approach limit f r/|v|; the reference of the SOFT=1 stiffness), then the
// arrival and the last result's stiffness times. Returns the
// deepest penetration reached; a constant `load` (N, along -z) stands for
// the water pushing behind it.
struct Drop {
  double radius = 0.05, mass = 1e-3, node_mass = 1e3, speed = 2.0, window = 1e-4, scale = 0.1, load = 0.0;
  int windows = 4000;
};
double deepest_penetration(const Drop& d, double* rebound_speed = nullptr) {
  constexpr double kApproachFraction = 0.5;  // the default of coupling.contact.approach_fraction
  SurfaceInterface surface = flat_square_face(d.node_mass);
  ParticleInterface particle;
  add_particle(particle, {0.1, 0.2, d.radius + 0.3 * d.speed * d.window}, {0.0, 0.0, -d.speed}, d.mass, d.radius);
  particle.id = {1};
  PenaltyContact contact;
  double deepest = 0, stiffness_time = 0;
  for (int w = 0; w < d.windows; ++w) {
    double reference = d.window;
    const ArrivalTimes arrival = arrival_times(particle, d.node_mass, 0.0);
    if (arrival.approach > 0) reference = std::min(reference, kApproachFraction * arrival.approach);
    double dt = reference;
    if (arrival.stiffness > 0) dt = std::min(dt, arrival.stiffness);
    if (stiffness_time > 0) dt = std::min(dt, stiffness_time);
    const ContactResult& r = contact.compute(particle, surface, {d.scale, 0.0, 0.0}, dt, reference);
    stiffness_time = r.stiffness_time;
    const double a = (r.particle_fz[0] - d.load) / d.mass;
    particle.z[0] += particle.vz[0] * dt + 0.5 * a * dt * dt;
    particle.vz[0] += a * dt;
    deepest = std::max(deepest, d.radius - particle.z[0]);
    if (d.load == 0 && particle.z[0] > d.radius && particle.vz[0] > 0) break;
  }
  if (rebound_speed) *rebound_speed = particle.vz[0];
  return deepest;
}

TEST(PenaltyContact, AParticleIsStoppedWithinItsRadiusAtAnySpeedWindowAndScale) {
  // Reference: the stop stiffness k = mu v_n^2/r^2 makes the spring's work
  // over the radius equal to the approach's kinetic energy; the force starts
  // at most f r (approach fraction f = 0.5) after the surface is crossed, so
  // the deepest penetration of a linear spring is r sqrt(1 + f^2); the
  // stiffening spring only makes it shallower. Without the stop stiffness
  // (s m*/dt^2 alone) particles sink to 1.2-1.6 r here, held only by the
  // stiffening spring.
  const double bound = std::sqrt(1.0 + 0.25);
  for (const double speed : {1.0, 100.0, 1000.0})
    for (const double scale : {0.01, 0.1, 1.0})
      for (const double window : {1e-8, 1e-6, 1e-4})
        for (const double mass_ratio : {1e-3, 1.0, 30.0}) {  // particle / node
          Drop d;
          d.speed = speed;
          d.scale = scale;
          d.window = window;
          d.mass = 1e-3;
          d.node_mass = d.mass / mass_ratio;
          const double deepest = deepest_penetration(d);
          EXPECT_LE(deepest, bound * d.radius) << "speed " << speed << " scale " << scale << " window " << window
                                               << " mass ratio " << mass_ratio;
        }
}

TEST(PenaltyContact, AStaticLoadCannotPushAParticleThroughTheGap) {
  // Reference: under a load F that a linear spring of the base stiffness
  // would hold only at 3 radii, the stiffening spring stops the particle
  // where its stored energy equals the load's work, F d = E(d), d < 1.5 r,
  // solved here by bisection. With windows limited to sqrt(mu/k_t) the
  // explicit motion stays stable. Tolerance 3 % of d (the window in which
  // the force starts).
  Drop d;
  d.speed = 0.5;
  const double k0 = d.scale * d.mass / (d.window * d.window);
  d.load = 3 * k0 * d.radius;
  double lo = 0, hi = kGap * d.radius * (1 - 1e-12);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    // Kinetic energy at contact plus the load's work, against what the spring stores.
    const double surplus = 0.5 * d.mass * d.speed * d.speed + d.load * mid - spring_energy(k0, d.radius, mid);
    (surplus > 0 ? lo : hi) = mid;
  }
  d.windows = 20000;
  const double deepest = deepest_penetration(d);
  std::printf("deepest %.5f r, energy balance %.5f r\n", deepest / d.radius, lo / d.radius);
  EXPECT_LT(deepest, kGap * d.radius);
  EXPECT_NEAR(deepest, lo, 0.03 * lo);
}

TEST(PenaltyContact, AParticleBehindAFaceByMoreThanItsRadiusIsCounted) {
  const double radius = 0.05;
  const SurfaceInterface surface = flat_square_face(1.0);
  ParticleInterface particles;
  add_particle(particles, {0.1, 0.1, -0.5 * radius}, Eigen::Vector3d::Zero(), 1e-3, radius);  // in contact only
  add_particle(particles, {0.2, 0.1, -1.5 * radius}, Eigen::Vector3d::Zero(), 1e-3, radius);  // through
  add_particle(particles, {-0.2, 0.1, -1.2 * radius}, Eigen::Vector3d::Zero(), 1e-3, radius);  // through
  particles.id = {10, 11, 12};
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {0.1, 0.0, 0.0}, 1e-4);
  EXPECT_EQ(r.particles_behind, 2);
  EXPECT_EQ(r.deepest_behind.particle, 11);
  EXPECT_EQ(r.deepest_behind.face, 0);
  EXPECT_NEAR(r.deepest_behind.depth, 1.5 * radius, 1e-12);
}

TEST(PenaltyContact, ReactionIsSplitByShapeFunctions) {
  // Reference: node reaction f_a = -N_a(xi_c, eta_c) F (Hallquist, Goudreau
  // & Benson 1985), at the particle's mid-window position. Tolerance 1e-13
  // relative to |F|.
  const double window = 1e-3, vx = 0.4, vy = -0.2, radius = 0.05;
  const double xi = 0.3 + 0.5 * window * vx, eta = -0.6 + 0.5 * window * vy;
  const SurfaceInterface surface = flat_square_face(1.0);
  ParticleInterface particles;
  add_particle(particles, {0.3, -0.6, radius - 2e-3}, Eigen::Vector3d(vx, vy, -1.0), 0.5, radius);
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {0.1, 0.2, 0.4}, window);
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
  add_particle(particles, {0.1, 0.1, radius + 1e-9}, {0.0, 0.0, 10.0}, 1.0, radius);   // just clear, leaving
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
  // Window 1 us: at mid-window the particle is still 0.75e-4 deep.
  const ContactResult& r = contact.compute(particles, surface, {0.1, 1.0, 0.0}, 1e-6);
  ASSERT_EQ(r.active_pairs, 1);
  EXPECT_GE(r.particle_fz[0], 0.0);
  EXPECT_EQ(r.particle_fz[0], 0.0);  // k delta = 7.5e6 N, c v_n = 2 sqrt(1e11) * 50 = 3.2e7 N: fully clipped
  EXPECT_GE(r.normal_force_sum, 0.0);

  // Approaching, the same damping adds to the spring force.
  particles.vz[0] = -50.0;
  EXPECT_GT(contact.compute(particles, surface, {0.1, 1.0, 0.0}, 1e-6).particle_fz[0], 0.1 / 1e-12 * 1e-4);
}

TEST(PenaltyContact, ForceAtMidWindowBouncesAParticleElastically) {
  // Reference: undamped penalty contact is elastic, so a particle dropped on
  // a fixed face leaves with the speed it came with (restitution 1). The
  // force is held over each window and the particle moves exactly under it;
  // evaluated at the window's start, the force would lag the motion and
  // return more energy than it took. Tolerance 1 % on the speed (the windows
  // in which contact begins and ends are only partly in contact).
  constexpr double kRestitutionTolerance = 0.01;
  const double radius = 0.05, mass = 1e-3, speed = 2.0, window = 1e-4;
  SurfaceInterface surface = flat_square_face(1e3);
  ParticleInterface particle;
  add_particle(particle, {0.1, 0.2, radius + 0.3 * speed * window}, {0.0, 0.0, -speed}, mass, radius);
  PenaltyContact contact;
  int windows_in_contact = 0;
  for (int w = 0; w < 1000 && particle.vz[0] <= speed && particle.z[0] < radius + speed * window; ++w) {
    const double f = contact.compute(particle, surface, {0.1, 0.0, 0.0}, window).particle_fz[0];
    if (f != 0.0) ++windows_in_contact;
    particle.z[0] += particle.vz[0] * window + 0.5 * f / mass * window * window;
    particle.vz[0] += f / mass * window;
  }
  std::printf("restitution %.5f over %d windows in contact\n", particle.vz[0] / speed, windows_in_contact);
  ASSERT_GT(windows_in_contact, 5);  // the contact was resolved, not jumped over
  EXPECT_NEAR(particle.vz[0] / speed, 1.0, kRestitutionTolerance);
}

// The restitution of a particle dropped on a fixed face, over windows as above.
double restitution(bool solid, const ContactParameters& parameters) {
  const double radius = 0.05, mass = 1e-3, speed = 2.0, window = 1e-4;
  const SurfaceInterface surface = flat_square_face(1e3);
  ParticleInterface particle;
  add_particle(particle, {0.1, 0.2, radius + 0.3 * speed * window}, {0.0, 0.0, -speed}, mass, radius);
  particle.solid.assign(1, solid ? 1 : 0);
  PenaltyContact contact;
  for (int w = 0; w < 1000 && particle.z[0] < radius + speed * window; ++w) {
    const double f = contact.compute(particle, surface, parameters, window).particle_fz[0];
    particle.z[0] += particle.vz[0] * window + 0.5 * f / mass * window * window;
    particle.vz[0] += f / mass * window;
  }
  return particle.vz[0] / speed;
}

TEST(PenaltyContact, ASolidParticleIsDampedWithTheSolidDampingRatio) {
  // Reference: an undamped spring returns the speed a particle came with
  // (restitution 1, within the 1 % of the test above); a critically damped
  // one keeps less than a quarter of the energy (restitution < 0.5; the
  // clipping at f_n = 0 lets the particle go before the spring is relaxed).
  // A grain (solid) takes solid_damping_ratio, water damping_ratio, in one
  // contact: the same ratio gives the same bounce, bitwise.
  ContactParameters parameters{0.1, 1.0, 0.0};
  parameters.solid_damping_ratio = 0.0;
  EXPECT_NEAR(restitution(true, parameters), 1.0, 0.01);
  const double fluid = restitution(false, parameters);
  EXPECT_LT(fluid, 0.5);
  parameters.solid_damping_ratio = 1.0;
  EXPECT_EQ(restitution(true, parameters), fluid);
}

// Two unit-wide faces meeting along x = 0, at rest: z = slope |x|, a crease
// (slope > 0) or a ridge (slope < 0). Nodes 0,1 on x = -1, 2,3 on x = 0,
// 4,5 on x = 1; face 0 on the left, face 1 on the right, normals upward.
SurfaceInterface two_faces_meeting_at_x0(double slope) {
  SurfaceInterface s;
  const double xs[6] = {-1, -1, 0, 0, 1, 1}, ys[6] = {-1, 1, -1, 1, -1, 1};
  for (int a = 0; a < 6; ++a) {
    s.x.push_back(xs[a]);
    s.y.push_back(ys[a]);
    s.z.push_back(slope * std::abs(xs[a]));
    s.vx.push_back(0.0);
    s.vy.push_back(0.0);
    s.vz.push_back(0.0);
    s.mass.push_back(1.0);
  }
  s.faces.push_back({0, 2, 3, 1});
  s.faces.push_back({2, 4, 5, 3});
  return s;
}

TEST(PenaltyContact, InAConcaveCreaseTheDeeperPenetrationIsResisted) {
  // Reference: in a V-shaped crease (two faces meeting at x = 0, each rising
  // 20 degrees from it) a particle just left of the crease touches both
  // faces; the force is k times the deeper penetration, along that face's
  // normal (deepest-segment search, penalty_contact.cpp). The least
  // penetrated face would be the left one here. Tolerance 1e-12 relative.
  const double slope = std::tan(20.0 * M_PI / 180.0), radius = 0.05, mass = 1e-3, scale = 0.1, window = 1e-4;
  const SurfaceInterface s = two_faces_meeting_at_x0(slope);
  const Eigen::Vector3d n_left = Eigen::Vector3d(slope, 0.0, 1.0).normalized();
  const Eigen::Vector3d n_right = Eigen::Vector3d(-slope, 0.0, 1.0).normalized();
  // 0.6 r in front of the left face at x = -0.005: the point itself lies just
  // right of the crease, nearer the right face's plane.
  const Eigen::Vector3d foot(-0.005, 0.1, slope * 0.005);
  const Eigen::Vector3d p = foot + 0.6 * radius * n_left;
  const double d_left = 0.6 * radius;
  const double d_right = p.dot(n_right);  // the right face's plane passes through the origin
  ASSERT_LT(d_right, d_left);             // the right face is penetrated more
  ASSERT_GT(p.x() - d_right * n_right.x(), 0.0);  // its projection is inside the right face
  ParticleInterface particle;
  add_particle(particle, p, Eigen::Vector3d::Zero(), mass, radius);
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particle, s, {scale, 0.0, 0.0}, window);
  const double k = scale * mass / (window * window);
  ASSERT_EQ(r.active_pairs, 1);
  EXPECT_EQ(r.particle_face[0], 1);
  const Eigen::Vector3d expected = spring_force(k, radius, radius - d_right) * n_right;
  EXPECT_LE((particle_force(r, 0) - expected).norm(), 1e-12 * expected.norm());
}

TEST(PenaltyContact, OverAConvexRidgeTheGapIsTheDistanceToTheRidge) {
  // Reference: a ridge (two faces meeting at x = 0, each falling 20 degrees
  // from it); a particle right above the ridge line projects beyond both
  // faces' edges, so its nearest surface point is on the ridge and the gap
  // is its height above it minus r, the normal straight up (the closest
  // point of a sphere's centre on the surface). Tolerance 1e-12 relative.
  const double slope = std::tan(20.0 * M_PI / 180.0), radius = 0.05, mass = 1e-3, scale = 0.1, window = 1e-4;
  const SurfaceInterface s = two_faces_meeting_at_x0(-slope);
  const double height = 0.6 * radius;
  ParticleInterface particle;
  add_particle(particle, {0.0, 0.1, height}, Eigen::Vector3d::Zero(), mass, radius);
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particle, s, {scale, 0.0, 0.0}, window);
  const double k = scale * mass / (window * window);
  ASSERT_EQ(r.active_pairs, 1);
  const Eigen::Vector3d expected = spring_force(k, radius, radius - height) * Eigen::Vector3d::UnitZ();
  EXPECT_LE((particle_force(r, 0) - expected).norm(), 1e-12 * expected.norm());
  // Beside the ridge, over the left face, the face's own normal applies.
  particle.x[0] = -0.2;
  particle.z[0] = -slope * 0.2 + height * std::sqrt(1 + slope * slope);
  const ContactResult& r2 = contact.compute(particle, s, {scale, 0.0, 0.0}, window);
  ASSERT_EQ(r2.active_pairs, 1);
  const Eigen::Vector3d n_left = Eigen::Vector3d(-slope, 0.0, 1.0).normalized();
  const Eigen::Vector3d expected2 = spring_force(k, radius, radius - height) * n_left;
  EXPECT_LE((particle_force(r2, 0) - expected2).norm(), 1e-9 * expected2.norm());
}

// One particle at rest over flat_square_face at height z, with an id so
// that the contact follows it from window to window.
ParticleInterface tracked_particle_at_rest(double z, double mass, double radius) {
  ParticleInterface particle;
  add_particle(particle, {0.1, 0.2, z}, Eigen::Vector3d::Zero(), mass, radius);
  particle.id = {7};
  return particle;
}

TEST(PenaltyContact, APenetrationThatAppearsFasterThanTheParticleApproachesIsIgnored) {
  // Reference: LS-DYNA's IGNORE option for initial penetrations (Theory
  // Manual, contact chapter): a particle found inside without having
  // approached (as under a face that erosion has just exposed) is not
  // pushed out; what it penetrates further is resisted as usual, k times the
  // further penetration in the spring. Penetration may grow by twice what the particle
  // closes in a window plus 1e-3 r before any is ignored. Tolerance 1e-12
  // relative.
  const double radius = 0.05, mass = 1e-3, scale = 0.1, window = 1e-4, depth = 0.6 * radius;
  const double allowance = 1e-3 * radius;
  const SurfaceInterface surface = flat_square_face(1.0);
  ParticleInterface particle = tracked_particle_at_rest(radius - depth, mass, radius);
  PenaltyContact contact;
  const double k = scale * mass / (window * window);
  auto force = [&] { return contact.compute(particle, surface, {scale, 0.0, 0.0}, window).particle_fz[0]; };
  EXPECT_NEAR(force(), spring_force(k, radius, allowance), 1e-12 * k * allowance);
  // Pushed a little further in, at rest: within the allowance, resisted.
  const double further = 0.5 * allowance;
  particle.z[0] -= further;
  EXPECT_NEAR(force(), spring_force(k, radius, allowance + further), 1e-12 * k * allowance);
  // Approaching at 1 m/s: it closes 1e-4 m per window and is resisted for it
  // (at its mid-window position, half a window further).
  particle.vz[0] = -1.0;
  const double closed = 1.0 * window;
  particle.z[0] -= closed;
  const double expected = spring_force(k, radius, allowance + further + closed + 0.5 * window * 1.0);
  EXPECT_NEAR(force(), expected, 1e-12 * expected);
  // Without ids every window stands alone: the whole penetration is pushed back.
  particle.id.clear();
  particle.vz[0] = 0.0;
  const double whole = depth + further + closed;
  EXPECT_NEAR(force(), spring_force(k, radius, whole), 1e-12 * spring_force(k, radius, whole));
}

TEST(PenaltyContact, BeforeAThinWallTheNearFacePushesNotTheFarOne) {
  // Reference: geometry. A wall half a radius thick (x in [0, r/2], faces at
  // x = 0 facing -x and x = r/2 facing +x, as erosion leaves between two
  // pits); a centre at x = -0.3 r is outside the solid, 0.3 r in front of the
  // near face and behind the far face's plane by 0.8 r. It must be pushed
  // back along -x by the near face (penetration 0.7 r) and not counted as got
  // through; the far face would push it through the wall.
  const double r = 0.05, t = 0.5 * r;
  SurfaceInterface s;
  const double ys[4] = {-1, 1, 1, -1}, zs[4] = {-1, -1, 1, 1};
  for (const double x : {0.0, t})
    for (int a = 0; a < 4; ++a) {
      s.x.push_back(x);
      s.y.push_back(ys[a]);
      s.z.push_back(zs[a]);
      s.vx.push_back(0.0);
      s.vy.push_back(0.0);
      s.vz.push_back(0.0);
      s.mass.push_back(1.0);
    }
  // Counter-clockwise seen from outside: (x2-x0) x (x3-x1) points out.
  s.faces.push_back({0, 3, 2, 1});  // x = 0, normal -x
  s.faces.push_back({4, 5, 6, 7});  // x = t, normal +x
  ParticleInterface p;
  add_particle(p, {-0.3 * r, 0.1, 0.2}, Eigen::Vector3d::Zero(), 1e-3, r);  // no id: nothing is ignored
  PenaltyContact contact;
  const ContactResult& result = contact.compute(p, s, {0.1, 0.0, 0.0}, 1e-4);
  ASSERT_EQ(result.active_pairs, 1);
  EXPECT_EQ(result.particle_face[0], 0);
  EXPECT_LT(result.particle_fx[0], 0.0);
  const double k = 0.1 * 1e-3 / 1e-8;
  EXPECT_NEAR(-result.particle_fx[0], spring_force(k, r, 0.7 * r), 1e-12 * k * r);
  EXPECT_EQ(result.particles_behind, 0);
}

// A block's convex edge along y: the top face z = 0 over x in [-1, 0]
// (normal +z) and the side face x = 0 over z in [-1, 0] (normal +x), sharing
// the edge nodes, as an element beside an eroded one shows them.
SurfaceInterface convex_edge() {
  SurfaceInterface s;
  const double xs[6] = {-1, 0, 0, -1, 0, 0}, ys[6] = {-1, -1, 1, 1, -1, 1}, zs[6] = {0, 0, 0, 0, -1, -1};
  for (int a = 0; a < 6; ++a) testing::add_node(s, {xs[a], ys[a], zs[a]}, 1.0);
  s.faces.push_back({0, 1, 2, 3});  // top, normal +z
  s.faces.push_back({4, 5, 2, 1});  // side, normal +x
  return s;
}

TEST(PenaltyContact, InsideABlocksEdgeTheNearestFacePushesTheCentreOut) {
  // Reference: geometry. A centre 0.2 r behind the side face and 0.8 r below
  // the top face projects into both; the way out is through the nearer, the
  // side face (penetration 1.2 r along +x). The deeper one would push the
  // particle up through the block along +z with 1.8 r, past the stiffening
  // spring's gap (particles in an eroded pit got so). Tolerance 1e-12 relative.
  const double r = 0.05, mass = 1e-3, scale = 0.1, window = 1e-4;
  ParticleInterface p;
  add_particle(p, {-0.2 * r, 0.1, -0.8 * r}, Eigen::Vector3d::Zero(), mass, r);  // no id: nothing is ignored
  PenaltyContact contact;
  const ContactResult& result = contact.compute(p, convex_edge(), {scale, 0.0, 0.0}, window);
  const double k = scale * mass / (window * window);
  ASSERT_EQ(result.active_pairs, 1);
  EXPECT_EQ(result.particle_face[0], 1);
  const Eigen::Vector3d expected = spring_force(k, r, 1.2 * r) * Eigen::Vector3d::UnitX();
  EXPECT_LE((particle_force(result, 0) - expected).norm(), 1e-12 * expected.norm());
}

TEST(PenaltyContact, APenetrationThatAppearsWithoutErosionIsResistedAndWithErosionIgnored) {
  // Reference: the IGNORE rule (penalty_contact.hpp) holds for faces that
  // erosion exposes, a new face revision. Within one revision a particle in
  // contact that is moved deeper without approaching (particle shifting does
  // that, or switching to another face of a crease) is resisted for all of
  // its penetration: ignoring each such jump let a particle creep through a
  // crater's floor. After the revision changes, the same jump is ignored.
  // Tolerance 1e-12 relative.
  const double radius = 0.05, mass = 1e-3, scale = 0.1, window = 1e-4;
  const double allowance = 1e-3 * radius, start = 0.1 * radius, jump = 0.2 * radius;
  SurfaceInterface surface = flat_square_face(1.0);
  ParticleInterface particle = tracked_particle_at_rest(radius - allowance, mass, radius);
  PenaltyContact contact;
  const double k = scale * mass / (window * window);
  auto force = [&] { return contact.compute(particle, surface, {scale, 0.0, 0.0}, window).particle_fz[0]; };
  ASSERT_NEAR(force(), spring_force(k, radius, allowance), 1e-12 * k * allowance);
  particle.z[0] = radius - start;  // pressed in at rest, within the revision: resisted
  force();
  particle.z[0] -= jump;
  EXPECT_NEAR(force(), spring_force(k, radius, start + jump), 1e-12 * spring_force(k, radius, start + jump));
  surface.face_revision = 1;  // the faces changed: the next jump is the face's, not the particle's
  particle.z[0] -= jump;
  const double resisted = start + jump + allowance;
  EXPECT_NEAR(force(), spring_force(k, radius, resisted), 1e-12 * spring_force(k, radius, resisted));
}

TEST(PenaltyContact, StiffnessTimeKeepsEachSpringAQuarterOfItsStabilityLimit) {
  // Reference: a two-body spring oscillates at omega = sqrt(k_t/mu), mu the
  // reduced mass of the particle and the face at the contact point
  // (1/sum N_a^2/m_a: four equal nodes at the centre weigh 4 m_n); central
  // differences are stable for dt < 2/omega, and the coupler keeps
  // k_t dt^2/mu <= 1: stiffness_time = sqrt(mu/k_t). Tolerance 1e-12.
  const double particle_mass = 2e-3, node_mass = 1e-3, radius = 0.05, depth = 1e-2, scale = 0.1, window = 1e-4;
  const SurfaceInterface surface = flat_square_face(node_mass);
  ParticleInterface particles;
  add_particle(particles, {0.0, 0.0, radius - depth}, Eigen::Vector3d::Zero(), particle_mass, radius);
  PenaltyContact contact;
  const ContactResult& r = contact.compute(particles, surface, {scale, 0.0, 0.0}, window);
  const double face_mass = 4 * node_mass, mu = particle_mass * face_mass / (particle_mass + face_mass);
  const double k0 = scale * node_mass / (window * window), g = kGap * radius;
  const double tangent = k0 * g * g / ((g - depth) * (g - depth));
  EXPECT_NEAR(r.stiffness_time, std::sqrt(mu / tangent), 1e-12 * std::sqrt(mu / tangent));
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
