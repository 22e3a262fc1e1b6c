#include "coupler/contact/nearest_face.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace awj::coupler {

namespace {

// The running choice over the faces visited: the nearest face, the least deep
// face p is behind (within its depth) and the nearest front point within
// the radius, each with ties to the lower face index.
struct FaceChoice {
  SelectedFace behind, front;
  int nearest_face = -1;
  double nearest = std::numeric_limits<double>::infinity();
  bool nearest_inside = false;

  FaceChoice() {
    behind.distance = -std::numeric_limits<double>::infinity();
    front.distance = std::numeric_limits<double>::infinity();
  }

  void visit(const FaceHash& hash, const SurfaceInterface& surface, int face, const Eigen::Vector3d& p, double radius) {
    const QuadProjection projection = project_onto_bilinear_quad(face_corners(surface, face), p);
    if (projection.normal.squaredNorm() == 0.0) return;  // degenerate face
    const double d = projection.signed_distance;
    const Eigen::Vector3d offset = p - projection.point;
    const double distance_to_face = unsigned_distance(projection, p);
    if (distance_to_face < nearest || (distance_to_face == nearest && face < nearest_face)) {
      nearest = distance_to_face;
      nearest_inside = projection.inside && d < 0.0;
      nearest_face = face;
    }
    if (projection.inside && d < 0.0) {
      const double max_depth = std::max(radius, 0.5 * hash.face_extent(face));
      if (d >= -max_depth && (d > behind.distance || (d == behind.distance && face < behind.face)))
        behind = {face, projection, d, projection.normal};
      return;
    }
    if (d < 0.0) return;  // beyond an edge, on the inner side of the face's plane
    const double distance = projection.inside ? d : offset.norm();
    if (distance > radius) return;
    if (distance < front.distance || (distance == front.distance && face < front.face)) {
      const Eigen::Vector3d normal = projection.inside || distance == 0.0 ? projection.normal : Eigen::Vector3d(offset / distance);
      front = {face, projection, distance, normal};
    }
  }

  // No face whose lower distance bound exceeds this can change the nearest
  // face or, once one is found, the front point (nor, before, a front point
  // within the radius).
  double bound(double radius) const { return front.face >= 0 ? front.distance : std::max(nearest, radius); }

  SelectedFace result() const {
    const bool inside = nearest_face >= 0 && nearest_inside;
    SelectedFace selected = inside && behind.face >= 0 ? behind : front;
    selected.nearest_face = nearest_face;
    selected.inside_depth = inside ? nearest : 0.0;
    return selected;
  }
};

struct Candidate {
  double lower;  // FaceHash::lower_distance
  int face;
};

}  // namespace

SelectedFace select_face(const FaceHash& hash, const SurfaceInterface& surface, const Eigen::Vector3d& p,
                         double radius) {
  // One buffer per thread, reused: no allocation per particle once grown.
  thread_local std::vector<Candidate> near;
  near.clear();
  for (const int face : hash.candidates(p))
    if (hash.inflated_box_contains(face, p)) near.push_back({hash.lower_distance(face, p), face});
  std::sort(near.begin(), near.end(),
            [](const Candidate& a, const Candidate& b) { return a.lower < b.lower || (a.lower == b.lower && a.face < b.face); });
  const double margin = lower_bound_margin(hash);
  FaceChoice choice;
  for (const Candidate& c : near) {
    if (c.lower > choice.bound(radius) + margin) break;  // nor any after it
    choice.visit(hash, surface, c.face, p, radius);
  }
  if (!(choice.nearest_face >= 0 && choice.nearest_inside)) return choice.result();
  // Inside: the least deep face p is behind may be any within its depth.
  FaceChoice all;
  for (const Candidate& c : near) all.visit(hash, surface, c.face, p, radius);
  return all.result();
}

SelectedFace select_face_exhaustive(const FaceHash& hash, const SurfaceInterface& surface, const Eigen::Vector3d& p,
                                    double radius) {
  FaceChoice all;
  for (const int face : hash.candidates(p))
    if (hash.inflated_box_contains(face, p)) all.visit(hash, surface, face, p, radius);
  return all.result();
}

}  // namespace awj::coupler
