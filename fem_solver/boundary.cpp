#include "fem_solver/boundary.hpp"

#include <cmath>
#include <stdexcept>

#include "fem_solver/parallel.hpp"

namespace awj::fem {

std::vector<PrescribedDof> fixed_dofs(const std::vector<FixedNodes>& fixed, const Nodes& nodes,
                                      double tolerance) {
  std::vector<PrescribedDof> dofs;
  for (const FixedNodes& region : fixed) {
    const bool flag[3] = {region.x, region.y, region.z};
    for (int n = 0; n < nodes.size(); ++n) {
      if (!region.region.contains(Eigen::Vector3d(nodes.x0[n], nodes.y0[n], nodes.z0[n]),
                                  tolerance))
        continue;
      for (int c = 0; c < 3; ++c)
        if (flag[c]) dofs.push_back({n, c, 0.0});
    }
  }
  return dofs;
}

void apply_prescribed_velocity(const std::vector<PrescribedDof>& dofs, Nodes& nodes) {
  double* v[3] = {nodes.vx.data(), nodes.vy.data(), nodes.vz.data()};
  const int count = static_cast<int>(dofs.size());
  // Serial: the list is short and a dof may appear in several regions.
  for (int k = 0; k < count; ++k) v[dofs[k].component][dofs[k].node] = dofs[k].velocity;
}

void zero_prescribed_acceleration(const std::vector<PrescribedDof>& dofs, double* ax, double* ay,
                                  double* az) {
  double* a[3] = {ax, ay, az};
  for (const PrescribedDof& dof : dofs) a[dof.component][dof.node] = 0.0;
}

Eigen::Vector3d unit_wall_normal(const RigidWall& wall, const std::string& field) {
  const double length = wall.normal.norm();
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument(field + ".normal must be a nonzero finite vector (got length " +
                                std::to_string(length) + ")");
  if (!wall.point.allFinite()) throw std::invalid_argument(field + ".point must be finite");
  return wall.normal / length;
}

Eigen::Vector3d enforce_rigid_wall(const Eigen::Vector3d& point, const Eigen::Vector3d& n,
                                   Nodes& nodes) {
  // Kinematic, frictionless planar rigid wall (LS-DYNA Theory Manual,
  // *RIGIDWALL_PLANAR): a penetrating node is returned to the plane and its
  // velocity component into the wall is removed; the wall impulse on the body
  // is m dv.
  double ix = 0, iy = 0, iz = 0;
  const int count = nodes.size();
  double* x = nodes.x.data();
  double* y = nodes.y.data();
  double* z = nodes.z.data();
  double* vx = nodes.vx.data();
  double* vy = nodes.vy.data();
  double* vz = nodes.vz.data();
  const double* m = nodes.mass.data();
#pragma omp parallel for reduction(+ : ix, iy, iz) schedule(static) if (count >= kMinParallelLoop)
  for (int k = 0; k < count; ++k) {
    const double gap =
        (x[k] - point[0]) * n[0] + (y[k] - point[1]) * n[1] + (z[k] - point[2]) * n[2];
    if (gap >= 0) continue;
    x[k] -= gap * n[0];
    y[k] -= gap * n[1];
    z[k] -= gap * n[2];
    const double vn = vx[k] * n[0] + vy[k] * n[1] + vz[k] * n[2];
    if (vn >= 0) continue;
    vx[k] -= vn * n[0];
    vy[k] -= vn * n[1];
    vz[k] -= vn * n[2];
    ix -= m[k] * vn * n[0];
    iy -= m[k] * vn * n[1];
    iz -= m[k] * vn * n[2];
  }
  return {ix, iy, iz};
}

}  // namespace awj::fem
