#pragma once
// Depth of penetration of the jet into the target, from the target's state.
//
// Definition: the depth of penetration at a point of the original top surface
// is the distance, measured along the jet direction d (unit, pointing into the
// target), from the original surface plane through the entry point to the
// first point of remaining (non-eroded) material met by the line entry + s d;
// eroded elements count as removed material. Material piled up above the
// original plane gives a negative depth. If the line meets no remaining
// material (cut through), the depth is the target's extent along d from the
// entry plane: max over all nodes' initial positions of (x0 - entry).d.
//
// The plane is the one through `entry` normal to d, so an entry 1 mm above a
// flat top with d normal to it gives +1 mm. The remaining material is bounded
// by the exterior faces of the live elements (Solver::surface_faces()) at the
// current node positions; each quad is split into the 4 triangles around its
// centroid (exact for a planar face, symmetric in the node order for a warped
// one), and the line meets them by the ray-triangle test of T. Moller and
// B. Trumbore, "Fast, minimum storage ray-triangle intersection", Journal of
// Graphics Tools 2(1), 21-28, 1997 (doi:10.1080/10867651.1997.10487468).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "fem_solver/nodes.hpp"

namespace awj::fem {

// Where the depth is measured: the single depth on the line entry + s
// direction, and the crater profile on the `points` parallel lines through
// entry + o across, o equally spaced in [-half_width, +half_width] (the
// profile's axis in the centric cross-section). `direction` and `across` are
// unit and perpendicular (the case reader makes them so).
struct PenetrationProbe {
  Eigen::Vector3d entry = Eigen::Vector3d::Zero();           // m, on the original top surface
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();     // unit, into the target
  Eigen::Vector3d across = Eigen::Vector3d::UnitX();         // unit, perpendicular to direction
  double half_width = 2e-3;                                  // m, > 0
  int points = 41;                                           // >= 2
  double footprint_radius = 0.0;                             // m, for mean_depth; 0: none
};

// The cut-through depth: max over all nodes of (x0 - entry).d (initial
// positions, eroded or detached nodes included); 0 for no nodes.
double through_depth(const Nodes& nodes, const Eigen::Vector3d& entry, const Eigen::Vector3d& direction);

// Smallest signed s over the intersections of the infinite line entry + s
// direction with the faces (current positions nodes.x/y/z), or through_depth
// if it meets none. `direction` unit. No allocation.
double depth_along_line(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                        const Eigen::Vector3d& entry, const Eigen::Vector3d& direction, double through_depth);

// The offset of profile point i in [0, points): -half_width + 2 half_width i / (points - 1).
double profile_offset(const PenetrationProbe& probe, int i);

// depth_along_line on the line entry + profile_offset(i) across, for each i,
// into `depth` (resized to probe.points; no allocation once it has that size).
void crater_profile(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                    const PenetrationProbe& probe, double through_depth, std::vector<double>& depth);
std::vector<double> crater_profile(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                                   const PenetrationProbe& probe, double through_depth);

// The crater's volume below the original plane, as a profilometer measures
// it: the integral of max(depth, 0) over the square of side 2 half_width
// about the entry in that plane (axes `across` and direction x across),
// by the midpoint rule on kCraterCells^2 cells (whatever probe.points),
// depth_along_line at each cell centre. Eroded and displaced material count alike: a crater of
// plastic flow with no element eroded has a volume, and material piled up
// above the plane counts nothing. Unlike the eroded volume, it does not jump
// by an element's volume when one erodes.
inline constexpr int kCraterCells = 81;
double crater_volume(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                     const PenetrationProbe& probe, double through_depth);

// The mean depth over the jet's footprint, the disc of radius
// probe.footprint_radius about the entry in the plane: the mean of
// max(depth, 0) over the centres of the kCraterCells^2 cells of the disc's
// bounding square that lie inside it (the midpoint rule of crater_volume), so
// it is the crater's volume under the jet divided by the footprint's area.
// Where a few grains have struck, the depth on the axis is whether one of
// them hit it, a single layer of elements; this mean converges with the
// mesh as the crater's volume does. 0 when footprint_radius is 0.
double mean_footprint_depth(const Nodes& nodes, const std::vector<std::array<int, 4>>& exterior_faces,
                            const PenetrationProbe& probe, double through_depth);

}  // namespace awj::fem
