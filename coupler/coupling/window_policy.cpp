#include "coupler/coupling/window_policy.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

namespace awj::coupler {

WindowChoice choose_window(const WindowPolicy& policy, const WindowInputs& in) {
  assert(!in.stable_steps.empty());
  assert(in.time_left > 0);
  const auto [lo, hi] = std::minmax_element(in.stable_steps.begin(), in.stable_steps.end());
  WindowChoice c{policy.scale * (policy.largest_base ? *hi : *lo), "stable step"};
  if (in.min_contact_radius > 0 && in.closing_speed > 0) {
    const double approach = policy.approach_fraction * in.min_contact_radius / in.closing_speed;
    if (approach < c.window) c = {approach, "contact approach"};
  }
  if (policy.max_window > 0 && policy.max_window < c.window) c = {policy.max_window, "max_window"};
  // A last window a hair longer than the time left would leave a sliver: take it whole.
  if (c.window >= in.time_left * (1 - 1e-9)) c = {in.time_left, "end time"};
  return c;
}

}  // namespace awj::coupler
