#pragma once
// The first contact of each abrasive particle with the coupled target: its
// speed and its angle to the surface then. Whether the garnet reaches the
// steel at the jet's speed, or the water's stagnation layer slows it first,
// decides the erosion (Finnie 1960, Wear 3:87: the volume cut grows with the
// impact speed to a power of 2 to 3 and depends on the impact angle).

#include <cstdint>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

namespace awj::sph {

struct Impact {
  double time;          ///< s, the start of the window of first contact
  std::int64_t id;      ///< particle id
  double speed;         ///< |v - v_surface|, m/s
  double normal_speed;  ///< -(v - v_surface) . n, m/s (> 0 towards the surface)
  double angle;         ///< between the relative velocity and the surface's plane, degrees (90: normal)
  Eigen::Vector3d position;
};

/// Equal bins over [lo, hi]; a value outside goes to the end bin it is nearest.
struct Histogram {
  std::vector<double> edges;    ///< bins + 1 values
  std::vector<long long> counts;
};
Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins);

class ImpactRecord {
 public:
  /// Particle `id` touches the surface whose outward normal is n (unit) and
  /// velocity v_s at `time`; only its first contact is kept.
  void touch(double time, std::int64_t id, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
             const Eigen::Vector3d& normal, const Eigen::Vector3d& surface_velocity);
  const std::vector<Impact>& impacts() const { return impacts_; }
  /// The impacts so far, for checkpoints (solver_state.hpp).
  template <class Visitor>
  void visit_state(Visitor& v);

 private:
  std::unordered_set<std::int64_t> seen_;
  std::vector<Impact> impacts_;
};

}  // namespace awj::sph
