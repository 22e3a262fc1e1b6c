#pragma once
// Nodal state, structure of arrays.

#include <utility>
#include <vector>

#include "fem_solver/state_visit.hpp"

namespace awj::fem {

struct Nodes {
  std::vector<double> x, y, z;     // current position (m)
  std::vector<double> x0, y0, z0;  // initial position (m)
  std::vector<double> vx, vy, vz;  // velocity (m/s), at the same time as x
  std::vector<double> ax, ay, az;  // total acceleration (internal + external) at the last step end
  std::vector<double> fx_ext, fy_ext, fz_ext;  // external force (N), set by the coupling
  std::vector<double> mass;                    // lumped mass (kg)
  int size() const { return static_cast<int>(x.size()); }
  void resize(int n);
  // Checkpoint and restart (state_visit.hpp): what evolves; x0 and mass are
  // the mesh's, rebuilt identically by the Solver from the same Config.
  template <class Visitor>
  void visit_state(Visitor& v) {
    const std::pair<const char*, std::vector<double>*> fields[] = {
        {"x", &x},   {"y", &y},   {"z", &z},   {"vx", &vx},         {"vy", &vy},         {"vz", &vz},
        {"ax", &ax}, {"ay", &ay}, {"az", &az}, {"fx_ext", &fx_ext}, {"fy_ext", &fy_ext}, {"fz_ext", &fz_ext}};
    for (auto [key, values] : fields) state_visit::same_size(v, key, *values);
  }
};

inline void Nodes::resize(int n) {
  for (auto* v :
       {&x, &y, &z, &x0, &y0, &z0, &vx, &vy, &vz, &ax, &ay, &az, &fx_ext, &fy_ext, &fz_ext, &mass})
    v->assign(static_cast<std::size_t>(n), 0.0);
}

}  // namespace awj::fem
