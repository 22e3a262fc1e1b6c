#include "coupler/contact/reaction_patch.hpp"

#include <algorithm>

#include "coupler/contact/bilinear_quad.hpp"

namespace awj::coupler {
namespace {

constexpr double kFaceToRadius = 1.5;     // a face smaller than r / 1.5 has its corners within r
constexpr double kFacingCosine = 0.5;     // a node faces the particle within 60 degrees

QuadCorners corners_of(const SurfaceInterface& s, int face) {
  QuadCorners c;
  for (int a = 0; a < 4; ++a) {
    const int n = s.faces[face][a];
    c[a] = {s.x[n], s.y[n], s.z[n]};
  }
  return c;
}

}  // namespace

void ReactionPatch::prepare(const SurfaceInterface& surface) {
  const std::size_t n = surface.node_count();
  area_.assign(n, 0.0);
  normal_.assign(n, Eigen::Vector3d::Zero());
  stamp_.assign(n, 0);
  spread_count_ = 0;
  for (std::size_t f = 0; f < surface.face_count(); ++f) {
    const QuadCorners c = corners_of(surface, static_cast<int>(f));
    // (x2 - x0) x (x3 - x1) / 2: the quad's area vector, outward.
    const Eigen::Vector3d area = 0.5 * (c[2] - c[0]).cross(c[3] - c[1]);
    for (int a = 0; a < 4; ++a) {
      area_[surface.faces[f][a]] += 0.25 * area.norm();
      normal_[surface.faces[f][a]] += 0.25 * area;
    }
  }
  for (Eigen::Vector3d& v : normal_)
    if (v.squaredNorm() > 0.0) v.normalize();
}

bool ReactionPatch::weigh(const FaceHash& hash, const SurfaceInterface& surface, int face,
                          const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double radius) {
  nodes_.clear();
  weights_.clear();
  if (!(kFaceToRadius * hash.face_extent(face) < radius)) return false;  // the hash's extent: the largest edge of the face's box
  // Every face with a node within r of the point is a candidate of its cell:
  // the hash inflates each face's box by at least 2 r_max (face_hash.hpp).
  ++spread_count_;  // a node is looked at once per patch (faces share nodes)
  const double inverse_r2 = 1.0 / (radius * radius);
  double total = 0.0;
  for (const int f : hash.candidates(point)) {
    for (int a = 0; a < 4; ++a) {
      const int n = surface.faces[f][a];
      if (stamp_[n] == spread_count_) continue;
      stamp_[n] = spread_count_;
      const double r2 = (Eigen::Vector3d(surface.x[n], surface.y[n], surface.z[n]) - point).squaredNorm();
      if (!(r2 < radius * radius) || normal_[n].dot(normal) < kFacingCosine) continue;
      const double w = area_[n] * (1.0 - r2 * inverse_r2);
      nodes_.push_back(n);
      weights_.push_back(w);
      total += w;
    }
  }
  if (!(total > 0.0)) {
    nodes_.clear();
    weights_.clear();
    return false;
  }
  for (double& w : weights_) w /= total;
  return true;
}

bool ReactionPatch::spread(const FaceHash& hash, const SurfaceInterface& surface, int face,
                           const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double radius,
                           const Eigen::Vector3d& force, std::vector<double>& node_fx, std::vector<double>& node_fy,
                           std::vector<double>& node_fz) {
  if (!weigh(hash, surface, face, point, normal, radius)) return false;
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    node_fx[nodes_[k]] -= weights_[k] * force.x();
    node_fy[nodes_[k]] -= weights_[k] * force.y();
    node_fz[nodes_[k]] -= weights_[k] * force.z();
  }
  return true;
}

}  // namespace awj::coupler
