#pragma once
// The coupler's region of interest (wire::Box): unbounded, an axis-aligned
// box, or empty (lo > hi). Both roles filter what they send by it.
#include <algorithm>
#include <limits>

#include "protocol/coupling.pb.h"

namespace awj::protocol {

inline bool in_region(const wire::Box& b, double x, double y, double z) {
  if (b.unbounded()) return true;
  return x >= b.lo_x() && x <= b.hi_x() && y >= b.lo_y() && y <= b.hi_y() && z >= b.lo_z() && z <= b.hi_z();
}

/// Bounding box of points, grown by `margin` on every side; empty for no points.
template <class Coords>
wire::Box bounding_box(const Coords& x, const Coords& y, const Coords& z, double margin = 0.0) {
  wire::Box b;
  if (x.empty()) {
    b.set_lo_x(1);
    b.set_hi_x(-1);
    return b;
  }
  auto [xl, xh] = std::minmax_element(x.begin(), x.end());
  auto [yl, yh] = std::minmax_element(y.begin(), y.end());
  auto [zl, zh] = std::minmax_element(z.begin(), z.end());
  b.set_lo_x(*xl - margin); b.set_hi_x(*xh + margin);
  b.set_lo_y(*yl - margin); b.set_hi_y(*yh + margin);
  b.set_lo_z(*zl - margin); b.set_hi_z(*zh + margin);
  return b;
}

inline bool is_empty(const wire::Box& b) {
  return !b.unbounded() && (b.lo_x() > b.hi_x() || b.lo_y() > b.hi_y() || b.lo_z() > b.hi_z());
}

inline wire::Box grown(wire::Box b, double margin) {
  if (b.unbounded() || is_empty(b)) return b;
  b.set_lo_x(b.lo_x() - margin); b.set_hi_x(b.hi_x() + margin);
  b.set_lo_y(b.lo_y() - margin); b.set_hi_y(b.hi_y() + margin);
  b.set_lo_z(b.lo_z() - margin); b.set_hi_z(b.hi_z() + margin);
  return b;
}

}  // namespace awj::protocol
