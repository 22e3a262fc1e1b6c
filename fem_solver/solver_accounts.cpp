// What the Solver reports of itself: momentum, kinetic energy, the energy
// account, the rigid walls' forces.
#include <stdexcept>
#include <string>

#include "fem_solver/parallel.hpp"
#include "fem_solver/solver.hpp"

namespace awj::fem {

Eigen::Vector3d Solver::momentum() const {
  double px = 0, py = 0, pz = 0;
  const int count = nodes_.size();
#pragma omp parallel for reduction(+ : px, py, pz) schedule(static) if (count >= kMinParallelLoop)
  for (int k = 0; k < count; ++k) {
    if (!node_live_[k]) continue;
    px += nodes_.mass[k] * nodes_.vx[k];
    py += nodes_.mass[k] * nodes_.vy[k];
    pz += nodes_.mass[k] * nodes_.vz[k];
  }
  return {px, py, pz};
}

double Solver::kinetic_energy() const {
  // Within a coarse level's interval a node's velocity holds the whole
  // first half of that level's impulse; its velocity now is the one that
  // has taken (t - t_start) of the level's force instead
  // (time_levels.hpp): v + sum_k ((t - t_start,k) - h_start,k) a_k over the
  // levels in progress. Zero at the end of a cycle and when single rate.
  int progress[kMaxTimeLevel] = {}, in_progress = 0;
  double lag[kMaxTimeLevel + 1] = {};
  for (int l = 1; l <= max_level_; ++l)
    if (!level_starts(l)) {
      progress[in_progress++] = l;
      lag[l] = (time_ - level_start_time_[l]) - level_half_[l];
    }
  double energy = 0;
  const int count = nodes_.size();
  const std::size_t block = 3 * static_cast<std::size_t>(count);
#pragma omp parallel for reduction(+ : energy) schedule(static) if (count >= kMinParallelLoop)
  for (int k = 0; k < count; ++k) {
    if (!node_live_[k]) continue;
    double v[3] = {nodes_.vx[k], nodes_.vy[k], nodes_.vz[k]};
    for (int j = 0; j < in_progress; ++j) {
      const int l = progress[j];
      const double* a = level_acc_.data() + (l - 1) * block;
      for (int c = 0; c < 3; ++c) v[c] += lag[l] * a[c * count + k];
    }
    energy += 0.5 * nodes_.mass[k] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  return energy;
}

double Solver::work_in_progress() const {
  // The work the held forces of the coarse levels in progress have done
  // since their interval began, sum_k sum_n m a_k . (x - x_start,k): the
  // strain energy their elements have taken and will book at its end.
  double work = 0;
  const int count = nodes_.size();
  const std::size_t block = 3 * static_cast<std::size_t>(count);
  const double* now[3] = {nodes_.x.data(), nodes_.y.data(), nodes_.z.data()};
  for (int l = 1; l <= max_level_; ++l) {
    if (level_starts(l)) continue;  // synchronised: nothing in progress
    const double* a = level_acc_.data() + (l - 1) * block;
    const double* start = level_start_x_.data() + (l - 1) * block;
    for (int k = 0; k < count; ++k) {
      if (!node_live_[k]) continue;
      double dot = 0;
      for (int c = 0; c < 3; ++c) dot += a[c * count + k] * (now[c][k] - start[c * count + k]);
      work += nodes_.mass[k] * dot;
    }
  }
  return work;
}

EnergyBalance Solver::energy_balance() const {
  EnergyBalance b;
  b.kinetic = kinetic_energy();
  // Within a coarse interval, with what its elements have taken so far.
  b.internal = internal_energy_ - work_in_progress();
  b.hourglass = hourglass_energy_;
  b.plastic_work = plastic_work_;
  b.eroded_kinetic = eroded_kinetic_;
  b.eroded_internal = eroded_internal_;
  b.eroded_hourglass = eroded_hourglass_;
  b.boundary_absorbed = boundary_absorbed_;
  b.external_work = external_work_;
  b.kinetic0 = steps_ > 0 ? kinetic0_ : b.kinetic;
  b.internal0 = steps_ > 0 ? internal0_ : b.internal;
  return b;
}

Eigen::Vector3d Solver::wall_force(int wall) const {
  if (wall < 0 || wall >= static_cast<int>(wall_force_.size()))
    throw std::out_of_range("wall_force: wall " + std::to_string(wall) + " out of range");
  return wall_force_[wall];
}

double Solver::wall_impulse_normal(int wall) const {
  if (wall < 0 || wall >= static_cast<int>(wall_impulse_normal_.size()))
    throw std::out_of_range("wall_impulse_normal: wall " + std::to_string(wall) + " out of range");
  return wall_impulse_normal_[wall];
}

}  // namespace awj::fem
