"""The region of a Welcome or Advance (awj.wire.Box, docs/protocol.md,
"Roles"): which entries the next State must contain."""


def contains(box, x, y, z):
    """True for a point in the box (bounds included); unbounded: every point;
    an empty box (lo > hi) holds none."""
    if box.unbounded:
        return True
    return (box.lo_x <= x <= box.hi_x and box.lo_y <= y <= box.hi_y and box.lo_z <= z <= box.hi_z)
