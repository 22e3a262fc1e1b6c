#pragma once
// The time levels of the mixed time integration (config.max_time_level,
// Solver): element e is updated every 2^k_e fine steps, at its own stable
// step rounded down to a power of two of the fine one, and gives its nodes
// its force as two half impulses, at the start and at the end of its
// interval (the kick-drift-kick form of the asynchronous variational
// integrator, Lew, Marsden, Ortiz & West 2003, Arch. Ration. Mech. Anal.
// 167:85, on a power-of-two clock: the element subcycling of Belytschko,
// Yen & Mullen 1979, Comput. Methods Appl. Mech. Eng. 17:259, with every
// node drifting at the fine step). Momentum is exact: an element's forces
// sum to zero and reach all its nodes at the same instants with the same
// weights.

#include <vector>

namespace awj::fem {

// The largest level: updates at most 64 fine steps apart.
inline constexpr int kMaxTimeLevel = 6;

// A coarse element's interval is at most 1 / kLevelMargin of its critical
// step: where the levels meet, a node takes impulses from both, and at the
// full critical step (margin 1) a bar graded 16:1, struck and left to ring
// for ten transits, gained 15 % of the energy put in; with 1.1 its account
// stayed within 0.7 %, with 1.25 within 0.6 % (tests/fem/
// mixed_time_integration_test.cpp has the bar).
inline constexpr double kLevelMargin = 1.25;

// level[e] = the largest k <= max_level with kLevelMargin 2^k fine_step <=
// critical[e], or 0 if there is none, for the live elements (eroded[e] ==
// 0); 0 where fine[e] != 0 (the elements that carry an external load) and
// for eroded ones. fine_step = the least of step (the fine step being
// taken: a coupling window may be shorter than the solver's own step) and
// the critical[e] of the live elements; it is returned (infinity when no
// element is live and step is infinite).
double assign_time_levels(const std::vector<double>& critical, const std::vector<unsigned char>& eroded,
                          const std::vector<unsigned char>& fine, int max_level, double step,
                          std::vector<unsigned char>& level);

// The fine step at which every live element meets its own limit:
// min over them of critical[e] / 2^level[e] (infinity when none is live).
double fine_stable_step(const std::vector<double>& critical, const std::vector<unsigned char>& eroded,
                        const std::vector<unsigned char>& level);

}  // namespace awj::fem
