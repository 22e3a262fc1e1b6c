#pragma once
// The reaction of a particle larger than the faces it presses on, spread over
// the surface nodes under it instead of the four nodes of one face.
//
// Nodes-to-surface contact gives the reaction -F to the contact face's nodes
// with the shape functions at the contact point (Hallquist, Goudreau & Benson
// 1985). That is the load of a point: right while a particle is smaller than
// the faces, but on a target refined below the particle's size (a 0.18 mm
// garnet grain or a 0.3 mm water particle on 0.03-0.07 mm faces) it presses
// one face's corners into the solid. The strain under a point load grows
// without bound as the mesh is refined (Boussinesq), so craters, plastic work
// and hourglass energy then follow the mesh instead of converging.
//
// Here a particle of contact radius r whose face is smaller than r / 1.5
// (then all four corners of its face lie within r of the contact point c)
// gives -F to every surface node n within r of c that faces it, with weights
//   w_n = A_n (1 - |x_n - c|^2 / r^2) / sum_m A_m (1 - |x_m - c|^2 / r^2),
// A_n the node's share of the surface area (a quarter of each face's), so the
// pressure under the particle falls smoothly to zero at its rim and the
// weights change continuously as it moves; a node faces the particle when its
// area-weighted normal is within 60 degrees of the contact normal (so a thin
// plate's far side takes nothing). The weights sum to 1: the momentum is the
// same. A larger face keeps the shape functions.
#include <vector>

#include <Eigen/Core>

#include "coupler/contact/face_hash.hpp"
#include "coupler/contact/interface_data.hpp"

namespace awj::coupler {

class ReactionPatch {
 public:
  // Nodal areas and normals of this surface; buffers are reused.
  void prepare(const SurfaceInterface& surface);

  // The nodes under the patch of radius `radius` at the point `point`
  // (normal `normal`) on `face`, and their shares w_n / sum w_m (which sum to
  // 1), in nodes() and shares() until the next call. Returns false, with no
  // nodes, when the face is not smaller than radius / 1.5 or no node faces
  // the point within the radius: the caller uses the shape functions. The
  // hash must hold every face with a node within `radius` of the point in
  // the point's cell (FaceHash::build with a particle radius >= radius: its
  // boxes are padded by that radius across the face, by twice it along the
  // normal).
  bool weigh(const FaceHash& hash, const SurfaceInterface& surface, int face, const Eigen::Vector3d& point,
             const Eigen::Vector3d& normal, double radius);
  const std::vector<int>& nodes() const { return nodes_; }
  const std::vector<double>& shares() const { return weights_; }

  // Adds -force spread over the nodes weigh() finds to node_f*; false, adding
  // nothing, where weigh() is false.
  bool spread(const FaceHash& hash, const SurfaceInterface& surface, int face, const Eigen::Vector3d& point,
              const Eigen::Vector3d& normal, double radius, const Eigen::Vector3d& force, std::vector<double>& node_fx,
              std::vector<double>& node_fy, std::vector<double>& node_fz);

 private:
  std::vector<double> area_;                        // per node
  std::vector<Eigen::Vector3d> normal_;             // per node, unit (area-weighted)
  std::vector<int> nodes_;                          // of the patch being spread
  std::vector<double> weights_;                     // shares, once weigh() is done
  std::vector<unsigned> stamp_;                     // per node: the spread that last took it
  unsigned spread_count_ = 0;
};

}  // namespace awj::coupler
