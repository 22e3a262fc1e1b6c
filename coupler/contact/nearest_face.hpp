#pragma once
// The face of the target's surface a particle is tested against: the nearest
// surface point, on which side of the surface the particle's centre lies and
// how deep. Shared by the penalty contact and the surface support.

#include <cmath>

#include <Eigen/Core>

#include "coupler/contact/bilinear_quad.hpp"
#include "coupler/contact/face_hash.hpp"
#include "coupler/contact/interface_data.hpp"

namespace awj::coupler {

inline Eigen::Vector3d node_position(const SurfaceInterface& s, int node) { return {s.x[node], s.y[node], s.z[node]}; }
inline Eigen::Vector3d node_velocity(const SurfaceInterface& s, int node) { return {s.vx[node], s.vy[node], s.vz[node]}; }

inline QuadCorners face_corners(const SurfaceInterface& s, int face) {
  const auto& nodes = s.faces[face];
  return {node_position(s, nodes[0]), node_position(s, nodes[1]), node_position(s, nodes[2]),
          node_position(s, nodes[3])};
}

// Distance from p to a face: along the normal where p projects into it, to
// the clamped edge or corner point where it does not.
inline double unsigned_distance(const QuadProjection& q, const Eigen::Vector3d& p) {
  return q.inside ? std::abs(q.signed_distance) : (p - q.point).norm();
}

// Room kept when a face is skipped by its lower distance bound
// (FaceHash::lower_distance): a projection taken as inside up to
// kInsideTolerance beyond the face's edge measures its distance along the
// normal, a little shorter than to its point.
inline double lower_bound_margin(const FaceHash& hash) { return 1e-3 * hash.cell_size(); }

// The master segment a slave node is tested against: its projection, the
// signed distance of the particle's centre from the surface there and the
// contact normal; and whether the centre is inside the solid, and how deep.
struct SelectedFace {
  int face = -1;
  QuadProjection projection;
  double distance = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  int nearest_face = -1;
  double inside_depth = 0.0;  // > 0: the centre is inside the solid, this far from its surface
};

// The nearest point of the surface to a particle's centre p (LS-DYNA Theory
// Manual, contact chapter, nearest-segment search):
// - Inside or outside: p is inside the solid when the nearest point of the
//   surface (by unsigned distance over the faces near p: to the face where p
//   projects into it, to its closest edge or corner point where not) lies in
//   a face that p is behind. A centre behind one face's plane is not inside
//   if it is nearer another face's front: a particle in an eroded pit is
//   behind the far side of the pit's thin wall, and pushing it out along
//   that face's normal would push it into the wall. Nearest to an edge or a
//   corner, p is outside: that happens outside a convex rim, while a point
//   inside a concave crease projects into one of its faces, nearer.
// - p inside: of the faces p projects into, the one with the least deep
//   d = (p - x_c).n in [-max_depth, 0) (max_depth = max(r_p, extent/2), like
//   OpenRadioss TYPE7's gap-limited search): the nearest way out. Inside a
//   block's convex edge (an element beside an eroded one) p is behind its
//   top face and its side face; the deeper one would push p through the
//   block. (In a concave dent p can be in front of one face and behind its
//   neighbour: being inside, it takes the face it is behind, not the front
//   one, which would let it sink into the neighbour unresisted.)
// - p outside: the closest point within r_p over the faces it projects into
//   and, where it projects beyond a face's edge, the clamped point on that
//   edge or corner, for a face whose outer side p is on. The normal is then
//   (p - x_c)/|p - x_c|. Without the edges, a particle over a convex kink
//   (the rim of a dent, a bent row of faces) projects into neither face,
//   meets no resistance until it has sunk deep and is then thrown out with
//   energy it never gave; with them the gap is continuous over the kink.
// The faces are looked for down to max(2 r_p, extent/2) behind
// (FaceHash::inflation): a centre more than r_p inside has got through the
// contact, and since a particle closes at most its radius in a window (the
// approach limit), one that goes deeper is seen in that band on its way.
// Ties go to the lower face index so the choice does not depend on candidate
// order. For speed the faces are visited nearest bounding box first and the
// search stops where no further face can beat the nearest and the front
// point found (FaceHash::lower_distance); only where the nearest point then
// lies behind a face (p inside: the least deep face is wanted, which may lie
// beyond) are all faces projected. The choice is the same as projecting all.
SelectedFace select_face(const FaceHash& hash, const SurfaceInterface& surface, const Eigen::Vector3d& p,
                         double radius);
// The same choice with every face of p's cell projected: the reference the
// bounded search must equal (tests/coupler/test_nearest_face.cpp).
SelectedFace select_face_exhaustive(const FaceHash& hash, const SurfaceInterface& surface, const Eigen::Vector3d& p,
                                    double radius);

}  // namespace awj::coupler
