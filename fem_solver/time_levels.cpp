#include "fem_solver/time_levels.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace awj::fem {

double assign_time_levels(const std::vector<double>& critical, const std::vector<unsigned char>& eroded,
                          const std::vector<unsigned char>& fine, int max_level, double step,
                          std::vector<unsigned char>& level) {
  assert(max_level >= 0 && max_level <= kMaxTimeLevel);
  assert(critical.size() == eroded.size() && fine.size() == eroded.size());
  const std::size_t count = critical.size();
  double smallest = step;
  for (std::size_t e = 0; e < count; ++e)
    if (!eroded[e]) smallest = std::min(smallest, critical[e]);
  level.assign(count, 0);
  if (!std::isfinite(smallest)) return smallest;
  for (std::size_t e = 0; e < count; ++e) {
    if (eroded[e] || fine[e]) continue;
    int k = 0;
    // The largest k with kLevelMargin 2^k smallest <= critical, by doubling
    // (2^k smallest is exact in binary floating point).
    for (double step = 2 * smallest; k < max_level && step * kLevelMargin <= critical[e]; step *= 2) ++k;
    level[e] = static_cast<unsigned char>(k);
  }
  return smallest;
}

double fine_stable_step(const std::vector<double>& critical, const std::vector<unsigned char>& eroded,
                        const std::vector<unsigned char>& level) {
  double smallest = std::numeric_limits<double>::infinity();
  const std::size_t count = critical.size();
  for (std::size_t e = 0; e < count; ++e)
    if (!eroded[e]) smallest = std::min(smallest, std::ldexp(critical[e], -level[e]));
  return smallest;
}

}  // namespace awj::fem
