#pragma once
// Per-element state, structure of arrays.

#include <utility>
#include <vector>

#include "fem_solver/state_visit.hpp"

namespace awj::fem {

struct ElementState {
  std::vector<double> sxx, syy, szz, sxy, syz, szx;  // Cauchy stress (Pa); zero once eroded
  std::vector<double> volume;                        // current volume (m^3)
  std::vector<double> volume0;                       // initial volume (m^3)
  std::vector<double> critical_step;                 // time_step_scale * L / c_p (s)
  // MAT_PLASTIC_KINEMATIC state (zero while material.plastic is disabled):
  std::vector<double> bxx, byy, bzz, bxy, byz, bzx;  // back stress alpha (Pa), deviatoric
  std::vector<double> plastic_strain;                // effective plastic strain (-); frozen at erosion
  // Johnson-Cook state (johnson_cook.hpp; zero while material.johnson_cook is
  // disabled): temperature (K, T_room at the start) and damage D (-), both
  // frozen at erosion.
  std::vector<double> temperature, damage;
  // Energy the element has taken since the start (J): stress work
  // sum dt V sigma_mid : D (strain energy + plastic work) and hourglass
  // dissipation. Frozen at erosion, when they move to the solver's eroded totals.
  std::vector<double> internal_energy;
  std::vector<double> hourglass_energy;
  std::vector<unsigned char> eroded;  // 1 once the element is deleted (failure criterion met)
  int size() const { return static_cast<int>(volume.size()); }
  void resize(int n) {
    for (auto* v : {&sxx, &syy, &szz, &sxy, &syz, &szx, &volume, &volume0, &critical_step, &bxx, &byy,
                    &bzz, &bxy, &byz, &bzx, &plastic_strain, &temperature, &damage, &internal_energy,
                    &hourglass_energy})
      v->assign(static_cast<std::size_t>(n), 0.0);
    eroded.assign(static_cast<std::size_t>(n), 0);
  }
  // Checkpoint and restart (state_visit.hpp): everything but volume0, the
  // mesh's, rebuilt identically by the Solver from the same Config.
  template <class Visitor>
  void visit_state(Visitor& v) {
    const std::pair<const char*, std::vector<double>*> fields[] = {
        {"sxx", &sxx}, {"syy", &syy}, {"szz", &szz}, {"sxy", &sxy}, {"syz", &syz}, {"szx", &szx},
        {"volume", &volume}, {"critical_step", &critical_step}, {"bxx", &bxx}, {"byy", &byy}, {"bzz", &bzz},
        {"bxy", &bxy}, {"byz", &byz}, {"bzx", &bzx}, {"plastic_strain", &plastic_strain},
        {"temperature", &temperature}, {"damage", &damage}, {"internal_energy", &internal_energy},
        {"hourglass_energy", &hourglass_energy}};
    for (auto [key, values] : fields) state_visit::same_size(v, key, *values);
    state_visit::same_size(v, "eroded", eroded);
  }
};

}  // namespace awj::fem
