#include "coupler/contact/face_hash.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

namespace awj::coupler {
namespace {

// Keeps every grid dimension below 2^21 so a cell key packs into 63 bits.
constexpr std::int64_t kMaxCellsPerAxis = std::int64_t{1} << 20;

Eigen::Vector3d corner(const SurfaceInterface& s, int node) { return {s.x[node], s.y[node], s.z[node]}; }

// The unit normal at the face's centre, from its diagonals, and the largest
// chord |n_a - n0| of the corners' unit normals (from their two edges). The
// bilinear face's normal x_,xi x x_,eta is affine in (xi, eta), so it is a
// convex combination of the corners' normals; a cone of half-angle up to
// 90 degrees about n0 is convex, so the corners' largest turn bounds the
// turn anywhere on the face.
double centre_normal_and_turn(const SurfaceInterface& surface, std::size_t f, Eigen::Vector3d& n0) {
  const auto& q = surface.faces[f];
  const Eigen::Vector3d c[4] = {corner(surface, q[0]), corner(surface, q[1]), corner(surface, q[2]),
                                corner(surface, q[3])};
  n0 = (c[2] - c[0]).cross(c[3] - c[1]).normalized();
  double turn = 0.0;
  for (int a = 0; a < 4; ++a) {
    const Eigen::Vector3d n = (c[(a + 1) % 4] - c[a]).cross(c[(a + 3) % 4] - c[a]);
    const double length = n.norm();
    turn = std::max(turn, length > 0.0 ? (n / length - n0).norm() : 2.0);
  }
  return turn;
}

}  // namespace

double FaceHash::inflation(double face_extent, double max_particle_radius) {
  // Deep enough to find a centre up to 2 r behind the face: the contact
  // counts a particle behind a face by more than its radius (PenaltyContact).
  return std::max(2 * max_particle_radius, 0.5 * face_extent) + 0.05 * face_extent;
}

void FaceHash::build(const SurfaceInterface& surface, double max_particle_radius) {
  const std::size_t face_count = surface.face_count();
  for (auto* v : {&box_min_x_, &box_min_y_, &box_min_z_, &box_max_x_, &box_max_y_, &box_max_z_, &own_min_x_,
                  &own_min_y_, &own_min_z_, &own_max_x_, &own_max_y_, &own_max_z_, &normal_x_, &normal_y_,
                  &normal_z_, &normal_turn_, &face_extent_})
    v->resize(face_count);
  entries_.clear();
  cell_keys_.clear();
  cell_begin_.clear();
  faces_.clear();
  if (face_count == 0) return;

  double largest_extent = 0.0;
  Eigen::Vector3d lo_all = Eigen::Vector3d::Constant(INFINITY), hi_all = Eigen::Vector3d::Constant(-INFINITY);
  for (std::size_t f = 0; f < face_count; ++f) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
    for (int node : surface.faces[f]) {
      const Eigen::Vector3d x(surface.x[node], surface.y[node], surface.z[node]);
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    const double extent = (hi - lo).maxCoeff();
    own_min_x_[f] = lo.x(), own_min_y_[f] = lo.y(), own_min_z_[f] = lo.z();
    own_max_x_[f] = hi.x(), own_max_y_[f] = hi.y(), own_max_z_[f] = hi.z();
    // Accepted contacts lie within `depth` of the face along its normal over
    // its footprint (pad each axis by the depth times that axis's share of
    // the normal, widened by how much the normal turns across a warped face),
    // or within a particle radius of its edges and corners (pad every axis
    // by the largest radius).
    const double depth = inflation(extent, max_particle_radius);
    Eigen::Vector3d n0;
    const double turn = centre_normal_and_turn(surface, f, n0);
    normal_x_[f] = n0.x(), normal_y_[f] = n0.y(), normal_z_[f] = n0.z(), normal_turn_[f] = turn;
    // Per axis, the largest |n_axis| the face's unit normal takes anywhere on it (<= 1).
    const Eigen::Vector3d spread = (n0.cwiseAbs().array() + turn).min(1.0).matrix();
    const Eigen::Vector3d pad = (depth * spread).cwiseMax(max_particle_radius) +
                                Eigen::Vector3d::Constant(1e-3 * extent);
    lo -= pad;
    hi += pad;
    box_min_x_[f] = lo.x(), box_min_y_[f] = lo.y(), box_min_z_[f] = lo.z();
    box_max_x_[f] = hi.x(), box_max_y_[f] = hi.y(), box_max_z_[f] = hi.z();
    face_extent_[f] = extent;
    largest_extent = std::max(largest_extent, extent);
    lo_all = lo_all.cwiseMin(lo);
    hi_all = hi_all.cwiseMax(hi);
  }

  cell_size_ = std::max(largest_extent, 2.0 * max_particle_radius);
  const double span = (hi_all - lo_all).maxCoeff();
  cell_size_ = std::max(cell_size_, span / static_cast<double>(kMaxCellsPerAxis - 1));
  assert(cell_size_ > 0.0 && "validated faces have a positive extent");
  origin_ = lo_all;
  for (int axis = 0; axis < 3; ++axis)
    dims_[axis] = static_cast<std::int64_t>(std::floor((hi_all[axis] - lo_all[axis]) / cell_size_)) + 1;

  for (std::size_t f = 0; f < face_count; ++f) {
    std::int64_t first[3], last[3];
    const double lo[3] = {box_min_x_[f], box_min_y_[f], box_min_z_[f]};
    const double hi[3] = {box_max_x_[f], box_max_y_[f], box_max_z_[f]};
    for (int axis = 0; axis < 3; ++axis) {
      first[axis] = std::clamp<std::int64_t>(
          static_cast<std::int64_t>(std::floor((lo[axis] - origin_[axis]) / cell_size_)), 0, dims_[axis] - 1);
      last[axis] = std::clamp<std::int64_t>(
          static_cast<std::int64_t>(std::floor((hi[axis] - origin_[axis]) / cell_size_)), 0, dims_[axis] - 1);
    }
    std::int64_t cell[3];
    for (cell[2] = first[2]; cell[2] <= last[2]; ++cell[2])
      for (cell[1] = first[1]; cell[1] <= last[1]; ++cell[1])
        for (cell[0] = first[0]; cell[0] <= last[0]; ++cell[0])
          entries_.push_back({key_of(cell), static_cast<int>(f)});
  }

  sort_entries_by_cell();

  // Compress to one (key, first entry) per occupied cell, so a query binary
  // searches the occupied cells rather than all entries.
  faces_.resize(entries_.size());
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    faces_[i] = entries_[i].face;
    if (i == 0 || entries_[i].key != entries_[i - 1].key) {
      cell_keys_.push_back(entries_[i].key);
      cell_begin_.push_back(static_cast<int>(i));
    }
  }
  cell_begin_.push_back(static_cast<int>(entries_.size()));
}

void FaceHash::sort_entries_by_cell() {
  // LSD radix sort on the cell key, 11 bits per pass over the bits the grid
  // uses: linear in the entry count, and stable, so the faces of a cell stay
  // in ascending order (they were entered face by face).
  constexpr int kDigitBits = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
  const std::uint64_t cell_count = static_cast<std::uint64_t>(dims_[0] * dims_[1] * dims_[2]);
  const int key_bits = std::bit_width(cell_count - 1);
  scratch_.resize(entries_.size());
  std::array<std::size_t, kBuckets> offsets;
  for (int shift = 0; shift < key_bits; shift += kDigitBits) {
    offsets.fill(0);
    for (const CellEntry& e : entries_) ++offsets[(e.key >> shift) & (kBuckets - 1)];
    std::size_t running = 0;
    for (std::size_t& o : offsets) running += std::exchange(o, running);
    for (const CellEntry& e : entries_) scratch_[offsets[(e.key >> shift) & (kBuckets - 1)]++] = e;
    entries_.swap(scratch_);
  }
  assert(std::is_sorted(entries_.begin(), entries_.end(),
                        [](const CellEntry& a, const CellEntry& b) { return a.key < b.key; }));
}

bool FaceHash::cell_of(const Eigen::Vector3d& p, std::int64_t cell[3]) const {
  for (int axis = 0; axis < 3; ++axis) {
    const double c = std::floor((p[axis] - origin_[axis]) / cell_size_);
    // Written so a NaN coordinate also lands outside the grid.
    if (!(c >= 0.0 && c < static_cast<double>(dims_[axis]))) return false;
    cell[axis] = static_cast<std::int64_t>(c);
  }
  return true;
}

std::uint64_t FaceHash::key_of(const std::int64_t cell[3]) const {
  return static_cast<std::uint64_t>(cell[0] + dims_[0] * (cell[1] + dims_[1] * cell[2]));
}

std::span<const int> FaceHash::candidates(const Eigen::Vector3d& p) const {
  std::int64_t cell[3];
  if (cell_keys_.empty() || !cell_of(p, cell)) return {};
  const std::uint64_t key = key_of(cell);
  const auto found = std::lower_bound(cell_keys_.begin(), cell_keys_.end(), key);
  if (found == cell_keys_.end() || *found != key) return {};
  const std::size_t j = static_cast<std::size_t>(found - cell_keys_.begin());
  return {faces_.data() + cell_begin_[j], static_cast<std::size_t>(cell_begin_[j + 1] - cell_begin_[j])};
}

}  // namespace awj::coupler
