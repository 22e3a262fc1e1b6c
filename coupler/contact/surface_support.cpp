#include "coupler/contact/surface_support.hpp"

#include <algorithm>

#include "coupler/contact/bilinear_quad.hpp"
#include "coupler/contact/nearest_face.hpp"

namespace awj::coupler {
namespace {

// cos 30 deg: faces whose normals differ by more meet at a crease or a rim
// (an eroded element's wall and floor meet at 90 deg); a mesh's gently
// curved surface turns by less from face to face.
constexpr double kCreaseCosine = 0.8660254037844387;

// Whether a face within `reach` of p (its nearest point, clamped to the
// face) turns away from `normal` by more than the crease angle: one plane
// cannot stand for the surface over p's kernel there.
bool crease_within(const FaceHash& hash, const SurfaceInterface& surface, const Eigen::Vector3d& p,
                   const Eigen::Vector3d& normal, double reach) {
  const double margin = lower_bound_margin(hash);
  for (const int face : hash.candidates(p)) {
    if (!hash.inflated_box_contains(face, p)) continue;
    // Faces that cannot matter are not projected: one farther than the
    // reach (its lower distance bound), or one whose normal cannot turn
    // past the crease angle anywhere on it (n . N >= n0 . N - |n - n0|).
    if (hash.lower_distance(face, p) > reach + margin) continue;
    if (hash.centre_normal(face).dot(normal) - hash.normal_turn(face) > kCreaseCosine + 1e-12) continue;
    const QuadProjection q = project_onto_bilinear_quad(face_corners(surface, face), p);
    if (q.normal.squaredNorm() == 0.0) continue;  // degenerate face
    if (unsigned_distance(q, p) < reach && q.normal.dot(normal) < kCreaseCosine) return true;
  }
  return false;
}

}  // namespace

void SupportPlanes::clear() {
  particle.clear();
  for (auto* v : {&px, &py, &pz, &nx, &ny, &nz, &vx, &vy, &vz}) v->clear();
  first.assign(1, 0);
  node.clear();
  share.clear();
}

const SupportPlanes& SurfaceSupport::find(const ParticleInterface& particles, const SurfaceInterface& surface,
                                          double reach, double patch_radius) {
  planes_.clear();
  const std::size_t n = particles.size();
  if (n == 0 || surface.faces.empty() || !(reach > 0.0)) return planes_;
  // Faces are entered into the hash within max(2 r, extent / 2) of their
  // boxes: r = reach / 2 reaches every face within the reach.
  hash_.build(surface, 0.5 * reach);
  face_.assign(n, -1);
  xi_.resize(n);
  eta_.resize(n);
  point_.resize(3 * n);
  normal_.resize(3 * n);
  // Each iteration writes only its own particle's slots.
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    const Eigen::Vector3d p(particles.x[i], particles.y[i], particles.z[i]);
    const SelectedFace s = select_face(hash_, surface, p, reach);
    // Inside the solid the plane would mirror the fluid onto the wrong side:
    // the penalty contact pushes that particle out. Nearest to an edge or a
    // corner (beyond a convex rim: the plate's edge, a crater's lip) the
    // tangent plane turns from particle to particle around the rim and
    // mirrors neighbours next to the particle: the water there runs free,
    // held by the penalty contact alone (at a 6-particle jet on
    // jet_on_plate such planes blew the run up at the plate's edge).
    // In a crease (an eroded pit's floor and wall) or near a rim within the
    // kernel's reach, a plane mirrors the fluid across one face and leaves
    // the other unrepresented: the particle's kernel is short on that side,
    // and its pressure and particle shifting push it into that face (on
    // awjm_coarse_100MPa at 0.1275 mm, particles sank through the crater's
    // floor that way). Such particles too are held by the penalty contact alone.
    if (s.face < 0 || s.inside_depth > 0.0 || !(s.distance > 0.0) || !s.projection.inside) continue;
    if (crease_within(hash_, surface, p, s.normal, reach)) continue;
    face_[i] = s.face;
    xi_[i] = s.projection.xi;
    eta_[i] = s.projection.eta;
    // The point of the plane: the centre less its distance along the normal,
    // its projection onto the face.
    const Eigen::Vector3d x = p - s.distance * s.normal;
    for (int d = 0; d < 3; ++d) {
      point_[3 * i + d] = x[d];
      normal_[3 * i + d] = s.normal[d];
    }
  }
  // The reactions' patches, within the radius the hash holds every face
  // with a node in: its boxes are padded by reach / 2 (reaction_patch.hpp).
  patch_radius = std::min(patch_radius, 0.5 * reach);
  if (patch_radius > 0.0) patch_.prepare(surface);
  for (std::size_t i = 0; i < n; ++i) {
    const int face = face_[i];
    if (face < 0) continue;
    const auto& nodes = surface.faces[face];
    const auto shape = bilinear_shape_functions(xi_[i], eta_[i]);
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) v += shape[a] * node_velocity(surface, nodes[a]);
    planes_.particle.push_back(static_cast<std::uint32_t>(i));
    planes_.px.push_back(point_[3 * i]);
    planes_.py.push_back(point_[3 * i + 1]);
    planes_.pz.push_back(point_[3 * i + 2]);
    planes_.nx.push_back(normal_[3 * i]);
    planes_.ny.push_back(normal_[3 * i + 1]);
    planes_.nz.push_back(normal_[3 * i + 2]);
    planes_.vx.push_back(v.x());
    planes_.vy.push_back(v.y());
    planes_.vz.push_back(v.z());
    const Eigen::Vector3d point(point_[3 * i], point_[3 * i + 1], point_[3 * i + 2]);
    const Eigen::Vector3d normal(normal_[3 * i], normal_[3 * i + 1], normal_[3 * i + 2]);
    if (patch_radius > 0.0 && patch_.weigh(hash_, surface, face, point, normal, patch_radius)) {
      planes_.node.insert(planes_.node.end(), patch_.nodes().begin(), patch_.nodes().end());
      planes_.share.insert(planes_.share.end(), patch_.shares().begin(), patch_.shares().end());
    } else {
      for (int a = 0; a < 4; ++a) {
        planes_.node.push_back(nodes[a]);
        planes_.share.push_back(shape[a]);
      }
    }
    planes_.first.push_back(static_cast<std::uint32_t>(planes_.node.size()));
  }
  return planes_;
}

}  // namespace awj::coupler
