#pragma once
// Uniform-grid spatial hash of the master segments, so each slave node tests
// only the few segments near it: cost grows with particles + faces, not with
// their product (bucket sort of LS-DYNA / OpenRadioss TYPE7 search, reduced
// to one cell per query by inflating the segment boxes instead).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "coupler/contact/interface_data.hpp"

namespace awj::coupler {

class FaceHash {
 public:
  // Rebuilds the grid for this surface. Cell size is the larger of the
  // largest face's bounding-box extent and 2 * max_particle_radius; each face
  // is entered into every cell its inflated box overlaps. Buffers are reused.
  void build(const SurfaceInterface& surface, double max_particle_radius);

  // Faces whose inflated box overlaps the cell containing p, ascending.
  std::span<const int> candidates(const Eigen::Vector3d& p) const;

  // Cheap rejection before the closest-point projection. Inline: it runs
  // for every candidate of every query (a fifth of the coupler's time on the
  // default AWJM case as a call).
  bool inflated_box_contains(int face, const Eigen::Vector3d& p) const {
    return p.x() >= box_min_x_[face] && p.x() <= box_max_x_[face] && p.y() >= box_min_y_[face] &&
           p.y() <= box_max_y_[face] && p.z() >= box_min_z_[face] && p.z() <= box_max_z_[face];
  }
  // Distance from p to the face's own bounding box (its corners', not
  // inflated): no point of the face is nearer, so a face whose bound exceeds
  // the best distance found so far need not be projected.
  double lower_distance(int face, const Eigen::Vector3d& p) const {
    const double dx = std::max({own_min_x_[face] - p.x(), 0.0, p.x() - own_max_x_[face]});
    const double dy = std::max({own_min_y_[face] - p.y(), 0.0, p.y() - own_max_y_[face]});
    const double dz = std::max({own_min_z_[face] - p.z(), 0.0, p.z() - own_max_z_[face]});
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }

  double face_extent(int face) const { return face_extent_[face]; }
  double cell_size() const { return cell_size_; }
  std::size_t entry_count() const { return faces_.size(); }

  // A node can touch face f only within this distance of the face's box: the
  // deepest penetration the contact looks for, max(2 r, extent/2), plus room
  // for the parametric inside tolerance and round-off.
  static double inflation(double face_extent, double max_particle_radius);
  // The face's unit normal at its centre, and a bound on how far (as a
  // chord, |n - n_centre|) its unit normal turns from it anywhere on it.
  Eigen::Vector3d centre_normal(int face) const { return {normal_x_[face], normal_y_[face], normal_z_[face]}; }
  double normal_turn(int face) const { return normal_turn_[face]; }

 private:
  struct CellEntry {
    std::uint64_t key;
    int face;
  };

  void sort_entries_by_cell();
  bool cell_of(const Eigen::Vector3d& p, std::int64_t cell[3]) const;
  std::uint64_t key_of(const std::int64_t cell[3]) const;

  double cell_size_ = 0.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::int64_t dims_[3] = {0, 0, 0};

  // Inflated bounding box, own bounding box and extent per face (structure of arrays).
  std::vector<double> box_min_x_, box_min_y_, box_min_z_;
  std::vector<double> box_max_x_, box_max_y_, box_max_z_;
  std::vector<double> own_min_x_, own_min_y_, own_min_z_;
  std::vector<double> own_max_x_, own_max_y_, own_max_z_;
  std::vector<double> normal_x_, normal_y_, normal_z_, normal_turn_;
  std::vector<double> face_extent_;

  std::vector<CellEntry> entries_, scratch_;  // (cell, face) pairs, sorted by cell
  std::vector<std::uint64_t> cell_keys_;      // occupied cells, ascending
  std::vector<int> cell_begin_;               // first entry of each occupied cell, + end
  std::vector<int> faces_;                    // face of each sorted entry
};

}  // namespace awj::coupler
