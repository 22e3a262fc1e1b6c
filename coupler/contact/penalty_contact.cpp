#include "coupler/contact/penalty_contact.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "coupler/contact/bilinear_quad.hpp"
#include "coupler/contact/nearest_face.hpp"
#include "coupler/contact/penalty_spring.hpp"

namespace awj::coupler {
namespace {

constexpr double kBarrierGap = 1.5;  // of the contact radius: the stiffening spring's gap

// x + v window / 2 for every point of `from` (copy-assignment keeps the
// buffers' capacity, so a steady window does not allocate).
template <class Interface>
void predict_mid_window(const Interface& from, double window, Interface& to) {
  to = from;
  const double half = 0.5 * window;
  for (std::size_t i = 0; i < to.x.size(); ++i) {
    to.x[i] += half * to.vx[i];
    to.y[i] += half * to.vy[i];
    to.z[i] += half * to.vz[i];
  }
}

// sqrt(1 + zeta^2) - zeta: damping lowers a spring's explicit stability
// limit by this factor (LS-DYNA Theory Manual, time step control).
double damped_factor(double zeta) { return std::sqrt(1.0 + zeta * zeta) - zeta; }

// The reduced mass of a particle and the surface mass that takes its load.
double reduced(double particle_mass, double surface_mass) {
  return particle_mass * surface_mass / (particle_mass + surface_mass);
}

// The longest next window for a pair (find_and_resolve_contacts): the
// damped stability limit damped sqrt(mu/k_t), and half the time the particle
// needs to close the gap left to it where it is closing (0: it is not).
double pair_window(double damped, double reduced_mass, double tangent, double closing_time) {
  const double stable = damped * std::sqrt(reduced_mass / tangent);
  return closing_time > 0.0 ? std::min(stable, closing_time) : stable;
}

}  // namespace

ArrivalTimes arrival_times(const ParticleInterface& particles, double lightest_node_mass, double surface_speed) {
  ArrivalTimes t;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double speed = std::sqrt(particles.vx[i] * particles.vx[i] + particles.vy[i] * particles.vy[i] +
                                   particles.vz[i] * particles.vz[i]) + surface_speed;
    if (!(speed > 0.0)) continue;
    const double approach = particles.radius[i] / speed;
    // sqrt(mu/m_p) r/v = sqrt(mu/k_stop): the stop stiffness on the lightest node.
    const double stiffness =
        approach * std::sqrt(lightest_node_mass / (particles.mass[i] + lightest_node_mass));
    if (t.approach == 0.0 || approach < t.approach) t.approach = approach;
    if (t.stiffness == 0.0 || stiffness < t.stiffness) t.stiffness = stiffness;
  }
  return t;
}

const ContactResult& PenaltyContact::compute(const ParticleInterface& particles, const SurfaceInterface& surface,
                                             const ContactParameters& parameters, double window,
                                             double reference) {
  validate(particles);
  validate(surface);
  validate(parameters);
  validate_window(window);

  resize_buffers(particles.size(), surface.node_count());
  surface_changed_ = last_revision_ != surface.face_revision;  // also true in the first window
  last_revision_ = surface.face_revision;
  predict_mid_window(particles, window, predicted_particles_);
  predict_mid_window(surface, window, predicted_surface_);
  double max_radius = 0.0;
  for (const double r : particles.radius) max_radius = std::max(max_radius, r);
  hash_.build(predicted_surface_, max_radius);

  if (!(reference > 0.0)) reference = window;
  validate_window(reference);
  find_and_resolve_contacts(predicted_particles_, predicted_surface_, parameters, window, reference);
  carry_penetrations(predicted_particles_);
  if (parameters.spread_reaction) patch_.prepare(predicted_surface_);
  // A hash built with radius R holds, in a point's cell, every face with a
  // node within R of the point (its box padded by R on every axis); the
  // contact's own hash_ so serves patches of the particle's own radius only.
  if (parameters.spread_reaction && parameters.fluid_patch_radius > 0.0)
    fluid_patch_hash_.build(predicted_surface_, parameters.fluid_patch_radius);
  if (parameters.spread_reaction && parameters.reaction_radius_scale > 1.0)
    scaled_patch_hash_.build(predicted_surface_, parameters.reaction_radius_scale * max_radius);
  scatter_reactions(predicted_particles_, predicted_surface_, parameters);
  count_particles_behind(predicted_particles_);
  return result_;
}

void PenaltyContact::resize_buffers(std::size_t particle_count, std::size_t node_count) {
  // assign() keeps capacity, so steady-state windows do not allocate.
  for (auto* v : {&result_.particle_fx, &result_.particle_fy, &result_.particle_fz, &result_.particle_xi,
                  &result_.particle_eta, &normal_force_, &energy_, &penetration_, &ignored_, &stiffness_,
                  &stiffness_time_, &tangent_, &closing_time_, &behind_depth_, &point_x_, &point_y_, &point_z_,
                  &normal_x_, &normal_y_, &normal_z_})
    v->assign(particle_count, 0.0);
  result_.particle_face.assign(particle_count, -1);
  behind_face_.assign(particle_count, -1);
  for (auto* v : {&result_.node_fx, &result_.node_fy, &result_.node_fz}) v->assign(node_count, 0.0);
}

void PenaltyContact::find_and_resolve_contacts(const ParticleInterface& particles, const SurfaceInterface& surface,
                                               const ContactParameters& parameters, double window,
                                               double reference) {
  const std::int64_t count = static_cast<std::int64_t>(particles.size());
  const double inverse_window = 1.0 / window, inverse_reference = 1.0 / reference;
  // The windows follow the damped stability limit (damped_factor).
  const double fluid_zeta = parameters.damping_ratio, solid_zeta = parameters.solid_damping_ratio;
  const double fluid_damped = damped_factor(fluid_zeta), solid_damped = damped_factor(solid_zeta);
  const bool track = !particles.id.empty();
  const bool any_solid = !particles.solid.empty();

  // Each iteration writes only its own particle's slots: no locks, no atomics.
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t i = 0; i < count; ++i) {
    const Eigen::Vector3d p(particles.x[i], particles.y[i], particles.z[i]);
    const double radius = particles.radius[i];
    const bool solid = any_solid && particles.solid[i] != 0;
    const double zeta = solid ? solid_zeta : fluid_zeta, damped = solid ? solid_damped : fluid_damped;
    const SelectedFace selected = select_face(hash_, surface, p, radius);
    if (selected.inside_depth > radius) {
      behind_depth_[i] = selected.inside_depth;
      behind_face_[i] = selected.nearest_face;
    }
    if (selected.face < 0) continue;

    // Signed gap g = (p - x_c).n - r_p (Hallquist, Goudreau & Benson 1985,
    // penetration check l = n.(t - c); LS-DYNA Theory Manual, contact chapter).
    const QuadProjection& q = selected.projection;
    assert(std::abs(selected.normal.norm() - 1.0) < 1e-12);
    const double penetration = radius - selected.distance;
    if (!(penetration > 0.0)) continue;

    const auto& nodes = surface.faces[selected.face];
    const auto shape = bilinear_shape_functions(q.xi, q.eta);
    double smallest_mass = particles.mass[i];
    double mobility = 0.0;  // sum N_a^2 / m_a
    Eigen::Vector3d surface_velocity = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) {
      smallest_mass = std::min(smallest_mass, surface.mass[nodes[a]]);
      mobility += shape[a] * shape[a] / surface.mass[nodes[a]];
      surface_velocity += shape[a] * node_velocity(surface, nodes[a]);
    }
    // The face's mass at the contact point: a force F spread as N_a F
    // changes the point's velocity sum N_a dv_a = (sum N_a^2/m_a) F dt.
    // With the particle's, the reduced mass of the pair, mu = m_p m_s /
    // (m_p + m_s): the spring's frequency is sqrt(k/mu).
    const double face_mass = 1.0 / mobility;
    const double reduced_mass = reduced(particles.mass[i], face_mass);

    const Eigen::Vector3d& n = selected.normal;
    const Eigen::Vector3d relative_velocity = Eigen::Vector3d(particles.vx[i], particles.vy[i], particles.vz[i]) -
                                              surface_velocity;  // v_rel = v_p - sum N_a v_a
    const double normal_velocity = relative_velocity.dot(n);
    const double approach_speed = std::max(0.0, -normal_velocity);

    // What the particle carries from the last window: its penetration, the
    // part of it that is ignored (penalty_contact.hpp, carried_) and the
    // stiffness its contact was given.
    double ignored = 0.0, carried_stiffness = 0.0;
    if (track) {
      const auto last = std::lower_bound(carried_.begin(), carried_.end(), particles.id[i],
                                         [](const Carried& c, std::int64_t id) { return c.id < id; });
      const bool was = last != carried_.end() && last->id == particles.id[i];
      const double before = was ? last->penetration : 0.0, ignored_before = was ? last->ignored : 0.0;
      if (was) carried_stiffness = last->stiffness;
      // It may grow by what the particle closes in a window (twice, for the
      // acceleration within it) since the last one; any more is ignored if
      // the faces changed (erosion) or the particle is new to the contact,
      // and the ignored part shrinks as the particle backs out.
      const double allowed = 2.0 * approach_speed * window + 1e-3 * radius;
      const double appeared = surface_changed_ || !was ? std::max(0.0, penetration - before - allowed) : 0.0;
      ignored = std::min(ignored_before + appeared, penetration);
      penetration_[i] = penetration;
      ignored_[i] = ignored;
    }

    // The stiffness (docs/protocol.md, "Contact stiffness"):
    //  - k_soft = s m*/dt^2, LS-DYNA SOFT=1 soft-constraint stiffness with the
    //    coupling window as the step the force is held over (the reference
    //    window: before the contact's own limits), m* the smaller of the
    //    particle's and the face nodes' masses;
    //  - k_stop = m_p v_n^2 / r^2: the spring's work over the contact radius,
    //    1/2 k r^2, takes up the particle's kinetic energy of approach even on
    //    a face that does not give way, so it is stopped before its centre
    //    reaches the face whatever the window, speed and penalty scale.
    // A contact keeps the stiffness it started with while it lasts: a spring
    // stiffened while compressed (by a shorter window at the end of the run,
    // or a particle pushed faster by the water behind it) would release
    // energy it never stored. A harder push is taken by the stiffening
    // spring (penalty_spring.hpp) instead.
    // With particle_mass m* is the particle's own mass. The face nodes' mass
    // makes k_soft follow the element size (k ~ rho c^2 h where the target's
    // step sets the window), so that a finer target takes each impact on a
    // softer spring, longer and gentler (docs/awjm.md); the particle's makes
    // it stiffer as the window shortens, towards a contact that does not
    // give (the SOFT=1 idea: as stiff as the step allows). A grain's
    // window is then bounded by the mobility of the patch its reaction is
    // spread over (scatter_reactions), not of one face; water's stays its
    // face's, because the patches of a layer of water overlap and share
    // their nodes.
    const bool particle_mass = solid ? parameters.solid_particle_mass : parameters.fluid_particle_mass;
    const double stiffness_mass = particle_mass ? particles.mass[i] : smallest_mass;
    const double stop_stiffness = particles.mass[i] * approach_speed * approach_speed / (radius * radius);
    const double stiffness =
        carried_stiffness > 0.0
            ? carried_stiffness
            : std::max(parameters.penalty_scale * stiffness_mass * inverse_reference * inverse_reference, stop_stiffness);
    stiffness_[i] = stiffness;

    const double gap = ignored - penetration;  // effective signed gap, < 0 in contact
    if (!(gap < 0.0)) {
      stiffness_time_[i] = damped * std::sqrt(reduced_mass / stiffness);
      continue;
    }
    // The spring stiffens towards a penetration of 1.5 r (penalty_spring.hpp):
    // the pressure of the water behind a particle, which its own kinetic
    // energy does not measure, cannot push it through. Half a radius short of
    // 2 r, where its centre is a radius inside and it counts as got through,
    // for what a held force lets it overshoot within a window.
    const double barrier = kBarrierGap * radius;
    const PenaltySpring spring = penalty_spring(stiffness, barrier, -gap);
    // The window for which this pair stays explicit-stable with a margin of
    // 2 on the step, k_t dt^2/mu <= 1 (central differences: <= 4; LS-DYNA
    // Theory Manual, time step control), and the particle closes at most half
    // the gap left to it (the stiffness rises fast there): the next window
    // must not be longer.
    double closing_time = 0.0;
    if (approach_speed > 0.0) closing_time = 0.5 * std::max(barrier + gap, 0.01 * barrier) / approach_speed;
    stiffness_time_[i] = pair_window(damped, reduced_mass, spring.tangent, closing_time);
    tangent_[i] = spring.tangent;
    closing_time_[i] = closing_time;

    // f_n = f(p) - c v_n with c = 2 zeta sqrt(k_t mu) (LS-DYNA Theory Manual,
    // contact damping VDC as a fraction of critical), clipped at zero so the
    // contact never pulls (no adhesion).
    const double damping = 2.0 * zeta * std::sqrt(spring.tangent * reduced_mass);
    const double normal_force = std::max(0.0, spring.force - damping * std::max(0.0, normal_velocity));

    // Coulomb friction, f_t = -min(mu f_n, m*|v_t|/dt) v_t/|v_t|: the cap
    // can at most stop the relative slip within one window, which keeps the
    // explicit update stable (LS-DYNA Theory Manual, contact friction; the
    // same velocity-limited form as OpenRadioss TYPE7 with viscous friction).
    Eigen::Vector3d force = normal_force * n;
    const Eigen::Vector3d tangential_velocity = relative_velocity - normal_velocity * n;
    const double slip_speed = tangential_velocity.norm();
    if (parameters.friction > 0.0 && slip_speed > 0.0) {
      const double friction_force =
          std::min(parameters.friction * normal_force, smallest_mass * slip_speed * inverse_window);
      force -= (friction_force / slip_speed) * tangential_velocity;
    }

    result_.particle_fx[i] = force.x();
    result_.particle_fy[i] = force.y();
    result_.particle_fz[i] = force.z();
    result_.particle_face[i] = selected.face;
    result_.particle_xi[i] = q.xi;
    result_.particle_eta[i] = q.eta;
    point_x_[i] = q.point.x(); point_y_[i] = q.point.y(); point_z_[i] = q.point.z();
    normal_x_[i] = n.x(); normal_y_[i] = n.y(); normal_z_[i] = n.z();
    normal_force_[i] = normal_force;
    energy_[i] = spring.energy;  // penalty energy, int f dp (1/2 k g^2 while shallow)
  }
}

void PenaltyContact::carry_penetrations(const ParticleInterface& particles) {
  carried_next_.clear();
  if (!particles.id.empty())
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (penetration_[i] > 0.0) carried_next_.push_back({particles.id[i], penetration_[i], ignored_[i], stiffness_[i]});
  std::sort(carried_next_.begin(), carried_next_.end(), [](const Carried& a, const Carried& b) { return a.id < b.id; });
  carried_.swap(carried_next_);
}

void PenaltyContact::scatter_reactions(const ParticleInterface& particles, const SurfaceInterface& surface,
                                       const ContactParameters& parameters) {
  // Serial: several particles may push on the same node. The reaction -F is
  // distributed to the segment nodes with the shape functions at the contact
  // point, f_a = -N_a(xi_c, eta_c) F (Hallquist, Goudreau & Benson 1985;
  // LS-DYNA Theory Manual, contact chapter), so momentum is conserved; with
  // spread_reaction, a particle larger than its face spreads it over the
  // nodes within its radius (times reaction_radius_scale) instead
  // (reaction_patch.hpp).
  // A fluid particle's reaction covers fluid_patch_radius where that is set.
  const bool spread = parameters.spread_reaction;
  const bool fluid_patch = spread && parameters.fluid_patch_radius > 0.0;
  result_.normal_force_sum = 0.0;
  result_.penalty_energy = 0.0;
  result_.active_pairs = 0;
  result_.stiffness_time = 0.0;
  const std::size_t count = result_.particle_face.size();
  for (std::size_t i = 0; i < count; ++i) {
    const int face = result_.particle_face[i];
    if (face < 0) continue;
    const Eigen::Vector3d force(result_.particle_fx[i], result_.particle_fy[i], result_.particle_fz[i]);
    const bool solid = !particles.solid.empty() && particles.solid[i];
    const bool fluid = fluid_patch && !solid;
    const FaceHash& own_hash = parameters.reaction_radius_scale > 1.0 ? scaled_patch_hash_ : hash_;
    const FaceHash& patch_hash = fluid ? fluid_patch_hash_ : own_hash;
    if (!spread || !patch_.spread(patch_hash, surface, face, {point_x_[i], point_y_[i], point_z_[i]},
                                  {normal_x_[i], normal_y_[i], normal_z_[i]},
                                  fluid ? parameters.fluid_patch_radius
                                        : parameters.reaction_radius_scale * particles.radius[i],
                                  force,
                                  result_.node_fx, result_.node_fy, result_.node_fz)) {
      const auto shape = bilinear_shape_functions(result_.particle_xi[i], result_.particle_eta[i]);
      const auto& nodes = surface.faces[face];
      for (int a = 0; a < 4; ++a) {
        result_.node_fx[nodes[a]] -= shape[a] * force.x();
        result_.node_fy[nodes[a]] -= shape[a] * force.y();
        result_.node_fz[nodes[a]] -= shape[a] * force.z();
      }
    } else if (parameters.solid_particle_mass && solid) {
      bound_by_patch(i, particles.mass[i], surface, parameters.solid_damping_ratio);
    }
    result_.normal_force_sum += normal_force_[i];
    result_.penalty_energy += energy_[i];
    ++result_.active_pairs;
  }
  // Every spring set this window, active or held open by its ignored part.
  for (std::size_t i = 0; i < count; ++i)
    if (stiffness_time_[i] > 0.0 && (result_.stiffness_time == 0.0 || stiffness_time_[i] < result_.stiffness_time))
      result_.stiffness_time = stiffness_time_[i];

  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t a = 0; a < result_.node_fx.size(); ++a)
    total += Eigen::Vector3d(result_.node_fx[a], result_.node_fy[a], result_.node_fz[a]);
  result_.total_force_on_surface = total;
}

void PenaltyContact::bound_by_patch(std::size_t i, double particle_mass, const SurfaceInterface& surface,
                                    double zeta) {
  // The patch's mass at the load, 1 / sum w_n^2 / m_n: a force spread as
  // w_n F changes the load's velocity sum w_n dv_n = (sum w_n^2 / m_n) F dt,
  // as the face's shape functions do in find_and_resolve_contacts.
  double mobility = 0.0;
  const auto& nodes = patch_.nodes();
  const auto& shares = patch_.shares();
  for (std::size_t k = 0; k < nodes.size(); ++k) mobility += shares[k] * shares[k] / surface.mass[nodes[k]];
  assert(mobility > 0.0 && tangent_[i] > 0.0);
  stiffness_time_[i] = pair_window(damped_factor(zeta), reduced(particle_mass, 1.0 / mobility), tangent_[i],
                                   closing_time_[i]);
}

void PenaltyContact::count_particles_behind(const ParticleInterface& particles) {
  result_.particles_behind = 0;
  result_.deepest_behind = {};
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (behind_face_[i] < 0) continue;
    ++result_.particles_behind;
    if (behind_depth_[i] > result_.deepest_behind.depth) {
      const std::int64_t who = particles.id.empty() ? static_cast<std::int64_t>(i) : particles.id[i];
      result_.deepest_behind = {who, behind_face_[i], {particles.x[i], particles.y[i], particles.z[i]},
                                behind_depth_[i], particles.radius[i]};
    }
  }
}

}  // namespace awj::coupler
