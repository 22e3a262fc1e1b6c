#pragma once
// The tangent planes of a surface another participant simulates (the coupled
// target), one per particle near it, as the coupler sends them with each
// window (docs/protocol.md, "Surface support"). The fluid is mirrored across
// a particle's plane in its SPH sums (FluidDynamics::compute_surface_mirror),
// so that a particle next to the target has a full kernel, as at a rigid
// wall; what the mirror gives the particle is tallied per plane, for the
// coupler to take from the surface.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace awj::sph {

/// Structure of arrays; entry e acts on the particle whose
/// Particles::surface_plane is e.
struct SurfacePlanes {
  std::vector<double> px, py, pz;  ///< a point of the plane [m], moved with the surface each step
  std::vector<double> nx, ny, nz;  ///< unit normal, out of the solid into the fluid
  std::vector<double> vx, vy, vz;  ///< the surface's velocity [m/s]
  /// The mirror's terms at the last rate evaluation: acceleration [m/s^2],
  /// density rate [kg/m^3/s], specific energy rate [W/kg] and the power
  /// m_i (v_i . a + de/dt) they give the particle [W].
  std::vector<double> ax, ay, az, drho, de, power;
  std::vector<double> jx, jy, jz;  ///< impulse given to the particle since the planes were set [N s]

  std::size_t size() const { return px.size(); }
  /// Every field, for checkpoints (solver_state.hpp).
  template <class Visitor>
  void visit_state(Visitor& v);
  void clear() {
    for (auto* v : fields()) v->clear();
  }
  /// Adds a plane with zero terms and impulse; returns its index.
  std::size_t add(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, const Eigen::Vector3d& velocity) {
    const std::size_t e = size();
    for (auto* v : fields()) v->push_back(0.0);
    px[e] = point.x(); py[e] = point.y(); pz[e] = point.z();
    nx[e] = normal.x(); ny[e] = normal.y(); nz[e] = normal.z();
    vx[e] = velocity.x(); vy[e] = velocity.y(); vz[e] = velocity.z();
    return e;
  }
  /// The surface moves on at its velocity for dt.
  void move(double dt) {
    for (std::size_t e = 0; e < size(); ++e) {
      px[e] += dt * vx[e];
      py[e] += dt * vy[e];
      pz[e] += dt * vz[e];
    }
  }

 private:
  std::vector<std::vector<double>*> fields() {
    return {&px, &py, &pz, &nx, &ny, &nz, &vx, &vy, &vz, &ax, &ay, &az, &drho, &de, &power, &jx, &jy, &jz};
  }
};

}  // namespace awj::sph
