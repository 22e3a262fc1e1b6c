#include "coupler/contact/nearest_face.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace awj::coupler {

SelectedFace select_face(const FaceHash& hash, const SurfaceInterface& surface, const Eigen::Vector3d& p,
                         double radius) {
  SelectedFace behind, front;
  behind.distance = -std::numeric_limits<double>::infinity();
  front.distance = std::numeric_limits<double>::infinity();
  int nearest_face = -1;
  double nearest = std::numeric_limits<double>::infinity();
  bool nearest_inside = false;
  for (const int face : hash.candidates(p)) {
    if (!hash.inflated_box_contains(face, p)) continue;
    const QuadProjection projection = project_onto_bilinear_quad(face_corners(surface, face), p);
    if (projection.normal.squaredNorm() == 0.0) continue;  // degenerate face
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
      continue;
    }
    if (d < 0.0) continue;  // beyond an edge, on the inner side of the face's plane
    const double distance = projection.inside ? d : offset.norm();
    if (distance > radius) continue;
    if (distance < front.distance || (distance == front.distance && face < front.face)) {
      const Eigen::Vector3d normal = projection.inside || distance == 0.0 ? projection.normal : Eigen::Vector3d(offset / distance);
      front = {face, projection, distance, normal};
    }
  }
  const bool inside = nearest_face >= 0 && nearest_inside;
  SelectedFace selected = inside && behind.face >= 0 ? behind : front;
  selected.nearest_face = nearest_face;
  selected.inside_depth = inside ? nearest : 0.0;
  return selected;
}

}  // namespace awj::coupler
