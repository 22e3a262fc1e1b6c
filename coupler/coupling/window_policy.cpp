#include "coupler/coupling/window_policy.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace awj::coupler {

WindowChoice choose_window(const WindowPolicy& policy, const WindowInputs& in) {
  assert(!in.stable_steps.empty());
  assert(in.time_left > 0);
  const auto [lo, hi] = std::minmax_element(in.stable_steps.begin(), in.stable_steps.end());
  WindowChoice c{policy.scale * (policy.largest_base ? *hi : *lo), 0.0, "stable step"};
  if (kMaxSubcycles * *lo < c.window) c = {kMaxSubcycles * *lo, 0.0, "sub-cycling"};
  if (in.approach_time > 0) {
    const double approach = policy.approach_fraction * in.approach_time;
    if (approach < c.window) c = {approach, 0.0, "contact approach"};
  }
  if (in.region_time > 0 && in.region_time < c.window) c = {in.region_time, 0.0, "region reach"};
  if (policy.max_window > 0 && policy.max_window < c.window) c = {policy.max_window, 0.0, "max_window"};
  c.reference = c.window;
  if (in.stiffness_time > 0 && in.stiffness_time < c.window) c = {in.stiffness_time, c.reference, "contact stiffness"};
  // The end, planned evenly: within a hair of one window, take the rest
  // whole; with less than two windows left, take half of it, so that the
  // last window is as long as the one before it instead of a sliver (the
  // penalty stiffness of a new contact grows as 1/window^2).
  const double left = in.time_left;
  if (c.window >= left * (1 - 1e-9)) return {left, c.reference, "end time"};
  if (2 * c.window > left) return {0.5 * left, c.reference, "end time, split evenly"};
  return c;
}

}  // namespace awj::coupler
