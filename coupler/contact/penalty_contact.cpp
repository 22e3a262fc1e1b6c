#include "coupler/contact/penalty_contact.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "coupler/contact/bilinear_quad.hpp"

namespace awj::coupler {
namespace {

Eigen::Vector3d node_position(const SurfaceInterface& s, int node) { return {s.x[node], s.y[node], s.z[node]}; }
Eigen::Vector3d node_velocity(const SurfaceInterface& s, int node) { return {s.vx[node], s.vy[node], s.vz[node]}; }

QuadCorners face_corners(const SurfaceInterface& s, int face) {
  const auto& nodes = s.faces[face];
  return {node_position(s, nodes[0]), node_position(s, nodes[1]), node_position(s, nodes[2]),
          node_position(s, nodes[3])};
}

// The master segment a slave node is tested against: its projection, the
// signed distance of the particle's centre from the surface there and the
// contact normal.
struct SelectedFace {
  int face = -1;
  QuadProjection projection;
  double distance = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

// The nearest point of the surface to a particle's centre p (LS-DYNA Theory
// Manual, contact chapter, nearest-segment search):
// - p behind the surface: of the faces p projects into, the one with the
//   deepest d = (p - x_c).n in [-max_depth, 0) (max_depth = max(r_p,
//   extent/2), like OpenRadioss TYPE7's gap-limited search). In a concave
//   dent p can be in front of one face and behind its neighbour; the least
//   penetrated face would let it sink into the neighbour unresisted.
// - p in front: the closest point within r_p over the faces it projects into
//   and, where it projects beyond a face's edge, the clamped point on that
//   edge or corner, for a face whose outer side p is on. The normal is then
//   (p - x_c)/|p - x_c|. Without the edges, a particle over a convex kink
//   (the rim of a dent, a bent row of faces) projects into neither face,
//   meets no resistance until it has sunk deep and is then thrown out with
//   energy it never gave; with them the gap is continuous over the kink.
// Ties go to the lower face index so the choice does not depend on candidate
// order.
SelectedFace select_face(const FaceHash& hash, const SurfaceInterface& surface, const Eigen::Vector3d& p,
                         double radius) {
  SelectedFace behind, front;
  behind.distance = std::numeric_limits<double>::infinity();
  front.distance = std::numeric_limits<double>::infinity();
  for (const int face : hash.candidates(p)) {
    if (!hash.inflated_box_contains(face, p)) continue;
    const QuadProjection projection = project_onto_bilinear_quad(face_corners(surface, face), p);
    if (projection.normal.squaredNorm() == 0.0) continue;  // degenerate face
    const double d = projection.signed_distance;
    if (projection.inside && d < 0.0) {
      const double max_depth = std::max(radius, 0.5 * hash.face_extent(face));
      if (d >= -max_depth && (d < behind.distance || (d == behind.distance && face < behind.face)))
        behind = {face, projection, d, projection.normal};
      continue;
    }
    if (d < 0.0) continue;  // beyond an edge, on the inner side of the face's plane
    const Eigen::Vector3d offset = p - projection.point;
    const double distance = projection.inside ? d : offset.norm();
    if (distance > radius) continue;
    if (distance < front.distance || (distance == front.distance && face < front.face)) {
      const Eigen::Vector3d normal = projection.inside || distance == 0.0 ? projection.normal : Eigen::Vector3d(offset / distance);
      front = {face, projection, distance, normal};
    }
  }
  return behind.face >= 0 ? behind : front;
}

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

}  // namespace

double PenaltyContact::stability_limit(double effective_mass, double stiffness) {
  // Central differences on m x'' = -k x are stable for dt <= 2/omega,
  // omega = sqrt(k/m) (LS-DYNA Theory Manual, time step control).
  return 2.0 * std::sqrt(effective_mass / stiffness);
}

const ContactResult& PenaltyContact::compute(const ParticleInterface& particles, const SurfaceInterface& surface,
                                             const ContactParameters& parameters, double window) {
  validate(particles);
  validate(surface);
  validate(parameters);
  validate_window(window);

  resize_buffers(particles.size(), surface.node_count());
  predict_mid_window(particles, window, predicted_particles_);
  predict_mid_window(surface, window, predicted_surface_);
  double max_radius = 0.0;
  for (const double r : particles.radius) max_radius = std::max(max_radius, r);
  hash_.build(predicted_surface_, max_radius);

  find_and_resolve_contacts(predicted_particles_, predicted_surface_, parameters, window);
  carry_penetrations(predicted_particles_);
  scatter_reactions(predicted_surface_);
  return result_;
}

void PenaltyContact::resize_buffers(std::size_t particle_count, std::size_t node_count) {
  // assign() keeps capacity, so steady-state windows do not allocate.
  for (auto* v : {&result_.particle_fx, &result_.particle_fy, &result_.particle_fz, &result_.particle_xi,
                  &result_.particle_eta, &normal_force_, &energy_, &penetration_, &ignored_})
    v->assign(particle_count, 0.0);
  result_.particle_face.assign(particle_count, -1);
  for (auto* v : {&result_.node_fx, &result_.node_fy, &result_.node_fz}) v->assign(node_count, 0.0);
}

void PenaltyContact::find_and_resolve_contacts(const ParticleInterface& particles, const SurfaceInterface& surface,
                                               const ContactParameters& parameters, double window) {
  const std::int64_t count = static_cast<std::int64_t>(particles.size());
  const double inverse_window = 1.0 / window;
  const bool track = !particles.id.empty();

  // Each iteration writes only its own particle's slots: no locks, no atomics.
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t i = 0; i < count; ++i) {
    const Eigen::Vector3d p(particles.x[i], particles.y[i], particles.z[i]);
    const double radius = particles.radius[i];
    const SelectedFace selected = select_face(hash_, surface, p, radius);
    if (selected.face < 0) continue;

    // Signed gap g = (p - x_c).n - r_p (Hallquist, Goudreau & Benson 1985,
    // penetration check l = n.(t - c); LS-DYNA Theory Manual, contact chapter).
    const QuadProjection& q = selected.projection;
    assert(std::abs(selected.normal.norm() - 1.0) < 1e-12);
    const double penetration = radius - selected.distance;
    if (!(penetration > 0.0)) continue;

    const auto& nodes = surface.faces[selected.face];
    const auto shape = bilinear_shape_functions(q.xi, q.eta);
    double effective_mass = particles.mass[i];
    Eigen::Vector3d surface_velocity = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) {
      effective_mass = std::min(effective_mass, surface.mass[nodes[a]]);
      surface_velocity += shape[a] * node_velocity(surface, nodes[a]);
    }

    // k = s m*/dt^2: LS-DYNA SOFT=1 soft-constraint stiffness, with the
    // coupling window as the time step the force is held over.
    const double stiffness = parameters.penalty_scale * effective_mass * inverse_window * inverse_window;
    const Eigen::Vector3d& n = selected.normal;
    const Eigen::Vector3d relative_velocity = Eigen::Vector3d(particles.vx[i], particles.vy[i], particles.vz[i]) -
                                              surface_velocity;  // v_rel = v_p - sum N_a v_a
    const double normal_velocity = relative_velocity.dot(n);

    // What of the penetration is ignored (penalty_contact.hpp, carried_):
    // it may grow by what the particle closes in a window (twice, for the
    // acceleration within it) since the last one; any more is ignored, and
    // the ignored part shrinks as the particle backs out.
    double ignored = 0.0;
    if (track) {
      const auto last = std::lower_bound(carried_.begin(), carried_.end(), particles.id[i],
                                         [](const Carried& c, std::int64_t id) { return c.id < id; });
      const bool was = last != carried_.end() && last->id == particles.id[i];
      const double before = was ? last->penetration : 0.0, ignored_before = was ? last->ignored : 0.0;
      const double allowed = 2.0 * std::max(0.0, -normal_velocity) * window + 1e-3 * radius;
      ignored = std::min(ignored_before + std::max(0.0, penetration - before - allowed), penetration);
      penetration_[i] = penetration;
      ignored_[i] = ignored;
    }
    const double gap = ignored - penetration;  // effective signed gap, < 0 in contact
    if (!(gap < 0.0)) continue;

    // f_n = k(-g) - c v_n with c = 2 zeta sqrt(k m*) (LS-DYNA Theory Manual,
    // contact damping VDC as a fraction of critical), clipped at zero so the
    // contact never pulls (no adhesion).
    const double damping = 2.0 * parameters.damping_ratio * std::sqrt(stiffness * effective_mass);
    const double normal_force = std::max(0.0, stiffness * (-gap) - damping * normal_velocity);

    // Coulomb friction, f_t = -min(mu f_n, m*|v_t|/dt) v_t/|v_t|: the cap
    // can at most stop the relative slip within one window, which keeps the
    // explicit update stable (LS-DYNA Theory Manual, contact friction; the
    // same velocity-limited form as OpenRadioss TYPE7 with viscous friction).
    Eigen::Vector3d force = normal_force * n;
    const Eigen::Vector3d tangential_velocity = relative_velocity - normal_velocity * n;
    const double slip_speed = tangential_velocity.norm();
    if (parameters.friction > 0.0 && slip_speed > 0.0) {
      const double friction_force =
          std::min(parameters.friction * normal_force, effective_mass * slip_speed * inverse_window);
      force -= (friction_force / slip_speed) * tangential_velocity;
    }

    result_.particle_fx[i] = force.x();
    result_.particle_fy[i] = force.y();
    result_.particle_fz[i] = force.z();
    result_.particle_face[i] = selected.face;
    result_.particle_xi[i] = q.xi;
    result_.particle_eta[i] = q.eta;
    normal_force_[i] = normal_force;
    energy_[i] = 0.5 * stiffness * gap * gap;  // penalty energy 1/2 k g^2
  }
}

void PenaltyContact::carry_penetrations(const ParticleInterface& particles) {
  carried_next_.clear();
  if (!particles.id.empty())
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (penetration_[i] > 0.0) carried_next_.push_back({particles.id[i], penetration_[i], ignored_[i]});
  std::sort(carried_next_.begin(), carried_next_.end(), [](const Carried& a, const Carried& b) { return a.id < b.id; });
  carried_.swap(carried_next_);
}

void PenaltyContact::scatter_reactions(const SurfaceInterface& surface) {
  // Serial: several particles may push on the same node. The reaction -F is
  // distributed to the segment nodes with the shape functions at the contact
  // point, f_a = -N_a(xi_c, eta_c) F (Hallquist, Goudreau & Benson 1985;
  // LS-DYNA Theory Manual, contact chapter), so momentum is conserved.
  result_.normal_force_sum = 0.0;
  result_.penalty_energy = 0.0;
  result_.active_pairs = 0;
  const std::size_t count = result_.particle_face.size();
  for (std::size_t i = 0; i < count; ++i) {
    const int face = result_.particle_face[i];
    if (face < 0) continue;
    const auto shape = bilinear_shape_functions(result_.particle_xi[i], result_.particle_eta[i]);
    const auto& nodes = surface.faces[face];
    for (int a = 0; a < 4; ++a) {
      result_.node_fx[nodes[a]] -= shape[a] * result_.particle_fx[i];
      result_.node_fy[nodes[a]] -= shape[a] * result_.particle_fy[i];
      result_.node_fz[nodes[a]] -= shape[a] * result_.particle_fz[i];
    }
    result_.normal_force_sum += normal_force_[i];
    result_.penalty_energy += energy_[i];
    ++result_.active_pairs;
  }

  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t a = 0; a < result_.node_fx.size(); ++a)
    total += Eigen::Vector3d(result_.node_fx[a], result_.node_fy[a], result_.node_fz[a]);
  result_.total_force_on_surface = total;
}

}  // namespace awj::coupler
