#pragma once
// Per-element state, structure of arrays.

#include <vector>

namespace awj::fem {

struct ElementState {
  std::vector<double> sxx, syy, szz, sxy, syz, szx;  // Cauchy stress (Pa)
  std::vector<double> volume;                        // current volume (m^3)
  std::vector<double> volume0;                       // initial volume (m^3)
  std::vector<double> critical_step;                 // time_step_scale * L / c_p (s)
  // MAT_PLASTIC_KINEMATIC state (zero while material.plastic is disabled):
  std::vector<double> bxx, byy, bzz, bxy, byz, bzx;  // back stress alpha (Pa), deviatoric
  std::vector<double> plastic_strain;                // effective plastic strain (-)
  int size() const { return static_cast<int>(volume.size()); }
  void resize(int n) {
    for (auto* v : {&sxx, &syy, &szz, &sxy, &syz, &szx, &volume, &volume0, &critical_step, &bxx, &byy,
                    &bzz, &bxy, &byz, &bzx, &plastic_strain})
      v->assign(static_cast<std::size_t>(n), 0.0);
  }
};

}  // namespace awj::fem
