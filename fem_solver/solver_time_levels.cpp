// The Solver's mixed time integration (config.max_time_level,
// time_levels.hpp). A cycle is 2^max_level fine steps; a level-k interval
// covers 2^k of them, so every interval of every level ends at the cycle's
// end, where the levels are assigned anew. Within a step: the intervals
// that start take the first half of their elements' impulse in the first
// half kick (kick_and_drift), every node drifts, the levels whose interval
// ends update their elements on the mean velocity of the interval and give
// the second half in the second half kick (gather_and_kick<true>).
#include <algorithm>
#include <cassert>
#include <cmath>

#include "fem_solver/solver.hpp"

namespace awj::fem {

void Solver::assign_levels() {
  // An element that has carried an external (coupling) force on one of its
  // nodes stays at level 0: the contact acts at every step.
  const int count = num_elements();
  for (int e = 0; e < count; ++e) {
    if (loaded_element_[e]) continue;
    for (int node : elements_[e])
      if (node_loaded_[node]) loaded_element_[e] = 1;
  }
  // Relative to the fine step just taken (a window shorter than the
  // solver's own step leaves more elements room), or at the start to the
  // smallest critical step.
  assign_time_levels(state_.critical_step, state_.eroded, loaded_element_, max_level_, last_fine_step_,
                     element_level_);
  for (int k = 0; k <= max_level_; ++k) {
    level_one_point_[k].clear();
    level_full_[k].clear();
    level_full_block_[k].clear();
  }
  for (int e = 0; e < count; ++e) {
    if (state_.eroded[e]) continue;
    const int k = element_level_[e];
    if (full_block_[e] >= 0) {
      level_full_[k].push_back(e);
      level_full_block_[k].push_back(full_block_[e]);
    } else {
      level_one_point_[k].push_back(e);
    }
  }
  const double fine = fine_stable_step(state_.critical_step, state_.eroded, element_level_);
  if (std::isfinite(fine)) stable_dt_ = fine;
}

void Solver::begin_level_intervals(double dt) {
  starting_count_ = 0;
  if (max_level_ == 0) return;
  const std::size_t count = nodes_.x.size();
  for (int k = 1; k <= max_level_; ++k) {
    if (!level_starts(k)) continue;
    starting_levels_[starting_count_++] = k;
    level_start_time_[k] = time_;
    // The first half kick takes half of the planned interval, 2^k dt; the
    // second takes half of the interval as it was stepped.
    level_half_[k] = 0.5 * std::ldexp(dt, k);
    double* start = level_start_x_.data() + (k - 1) * 3 * count;
    std::copy(nodes_.x.begin(), nodes_.x.end(), start);
    std::copy(nodes_.y.begin(), nodes_.y.end(), start + count);
    std::copy(nodes_.z.begin(), nodes_.z.end(), start + 2 * count);
  }
}

ElementLoopTotals Solver::update_ending_levels(const ElementLoopInput& in, double dt) {
  ElementLoopTotals totals;
  const std::size_t count = nodes_.x.size();
  for (int k = 0; k <= max_level_; ++k) {
    if (!level_ends(k)) continue;
    ElementLoopInput level = in;
    level.skip = nullptr;
    if (k > 0) {
      // The elements of a coarse level strain over their whole interval:
      // the nodes' mean velocity over it, (x^{end} - x^{start}) / interval,
      // and x^{mid} = (x^{start} + x^{end}) / 2 in the element loop.
      const double interval = time_ + dt - level_start_time_[k];
      assert(interval > 0);
      level_half_[k] = 0.5 * interval;
      level.dt = interval;
      const double* start = level_start_x_.data() + (k - 1) * 3 * count;
      const double* now[3] = {nodes_.x.data(), nodes_.y.data(), nodes_.z.data()};
      for (int c = 0; c < 3; ++c)
        for (std::size_t i = 0; i < count; ++i)
          mean_velocity_[c * count + i] = (now[c][i] - start[c * count + i]) / interval;
      level.vx = mean_velocity_.data();
      level.vy = mean_velocity_.data() + count;
      level.vz = mean_velocity_.data() + 2 * count;
    }
    level.selected = level_one_point_[k].data();
    level.count = static_cast<int>(level_one_point_[k].size());
    if (level.count > 0) totals.add(element_loop(level, state_, element_force_.data()));
    const int full = static_cast<int>(level_full_[k].size());
    if (full > 0)
      totals.add(selective_reduced_loop(level, level_full_[k].data(), full, state_, points_, element_force_.data(),
                                        level_full_block_[k].data()));
    element_updates_ += level.count + full;
  }
  return totals;
}

void Solver::end_level_cycle() {
  // Every level's interval has just ended: all element forces are of this
  // instant. The new levels regroup them for the first half kick that
  // follows (level 0 into the internal acceleration, each coarser level
  // into its own).
  assign_levels();
  const int count = nodes_.size();
  const std::size_t block = 3 * static_cast<std::size_t>(count);
  std::fill(level_acc_.begin(), level_acc_.end(), 0.0);
  for (int k = 0; k < count; ++k) {
    double f[kMaxTimeLevel + 1][3] = {};
    for (int s = node_slot_offset_[k]; s < node_slot_offset_[k + 1]; ++s) {
      const double* slot = element_force_.data() + 3 * static_cast<std::size_t>(node_slot_[s]);
      const int l = element_level_[node_slot_[s] / 8];
      for (int i = 0; i < 3; ++i) f[l][i] += slot[i];
    }
    const double inv_mass = 1.0 / nodes_.mass[k];
    ax_int_[k] = f[0][0] * inv_mass;
    ay_int_[k] = f[0][1] * inv_mass;
    az_int_[k] = f[0][2] * inv_mass;
    for (int l = 1; l <= max_level_; ++l)
      for (int i = 0; i < 3; ++i) level_acc_[(l - 1) * block + i * count + k] = f[l][i] * inv_mass;
  }
}

}  // namespace awj::fem
