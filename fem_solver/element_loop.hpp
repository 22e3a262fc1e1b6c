#pragma once
// The element loop of one step (Solver::step): for every live element the
// velocity gradient at the mid-step configuration, the stress update (Jaumann
// elasticity, then the MAT_003 or the Johnson-Cook radial return), erosion
// (MAT_003 failure strains, Johnson-Cook damage), the internal and hourglass
// forces at x^{n+1} and the critical step. kLanes elements at a time, one per
// SIMD lane (hex8_lanes.hpp); the formulas are those of hex8, hourglass,
// elastic_material and plastic_kinematic, term for term, so the results
// agree with them to round-off; the Johnson-Cook return is johnson_cook_return
// itself, called lane by lane. Threads take whole batches and write only
// their own elements' entries; nothing is allocated.

#include <algorithm>
#include <array>
#include <limits>

#include "fem_solver/config.hpp"
#include "fem_solver/elastic_material.hpp"
#include "fem_solver/element_state.hpp"

namespace awj::fem {

struct ElementLoopInput {
  const std::array<int, 8>* elements = nullptr;
  int count = 0;
  const double *x = nullptr, *y = nullptr, *z = nullptr;     // x^{n+1}
  const double *vx = nullptr, *vy = nullptr, *vz = nullptr;  // v^{n+1/2}
  const double *x0 = nullptr, *y0 = nullptr, *z0 = nullptr;  // initial (principal-strain erosion)
  double dt = 0;
  LameConstants lame;
  double density = 0, wave_speed = 0;
  double hourglass_coefficient = 0, time_step_scale = 0;
  PlasticKinematic plastic;       // plastic.enabled == false: elastic
  double hardening_modulus = 0;  // E_p (plastic_hardening_modulus)
  JohnsonCook johnson_cook;      // instead of plastic when enabled (not both)
  // Elements with skip[e] != 0 are left alone (the fully integrated ones,
  // selective_reduced_hex.hpp); nullptr: none.
  const unsigned char* skip = nullptr;
  // When set, the loop runs over the elements selected[0 .. count - 1]
  // instead of 0 .. count - 1 (one time level of the mixed time
  // integration, time_levels.hpp).
  const int* selected = nullptr;
};

struct ElementLoopTotals {
  double internal_work = 0;   // sum dt V_mid sigma_mid : D
  double hourglass_work = 0;  // sum dt kappa |q|^2
  double plastic_work = 0;    // sum V_mid sigma_new : d eps^p (MAT_003 or Johnson-Cook)
  double smallest_step = std::numeric_limits<double>::infinity();
  int inverted = 0;  // elements with a non-positive volume: untouched, force zero
  int first_inverted = std::numeric_limits<int>::max();  // the lowest index among them
  int failed = 0;    // elements that met a failure criterion: state.eroded = 2

  // Sums and minima of two parts of the element loop.
  void add(const ElementLoopTotals& o) {
    internal_work += o.internal_work;
    hourglass_work += o.hourglass_work;
    plastic_work += o.plastic_work;
    smallest_step = std::min(smallest_step, o.smallest_step);
    inverted += o.inverted;
    first_inverted = std::min(first_inverted, o.first_inverted);
    failed += o.failed;
  }
};
// The threads' totals of a parallel element loop, merged.
#pragma omp declare reduction(merge_totals : ElementLoopTotals : omp_out.add(omp_in))

// Writes force[24 e + 3 a + i] (zero for failed and inverted elements, left
// alone for eroded ones) and the state's stress, back stress, plastic strain,
// temperature, damage, energies, volume, critical step and erosion flag.
ElementLoopTotals element_loop(const ElementLoopInput& in, ElementState& state, double* force);

}  // namespace awj::fem
