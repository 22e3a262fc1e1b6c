#pragma once
// How the coupler sizes each window (docs/protocol.md, "Windows").
//
// window = min(scale * base, approach limit, max_window, time left), where
//  - base is the largest (default) or smallest stable step the participants
//    report: with the largest, the participant with the smaller step sub-cycles;
//  - the approach limit keeps penalty contact stable and tunnel-free: a particle
//    may close at most `approach_fraction` of its contact radius in one window,
//    dt <= f r_min / (v_particles + v_surface).
// The SOFT=1-style stiffness k = s m*/dt^2 is then stable for any s < 4, since
// an explicit spring is stable while dt < 2 sqrt(m*/k) = 2 dt / sqrt(s)
// (LS-DYNA Theory Manual, contact time-step control).
#include <string>
#include <vector>

namespace awj::coupler {

struct WindowPolicy {
  bool largest_base = true;
  double scale = 1.0;
  double max_window = 0.0;  // 0: none
  double approach_fraction = 0.5;
};

struct WindowInputs {
  std::vector<double> stable_steps;  // one per participant, s
  double min_contact_radius = 0.0;   // over the particles sent, m (0: no particles)
  double closing_speed = 0.0;        // max particle speed + max surface speed, m/s
  double time_left = 0.0;            // end time - now, s
};

struct WindowChoice {
  double window;
  std::string limited_by;  // "stable step", "contact approach", "max_window", "end time"
};

WindowChoice choose_window(const WindowPolicy& policy, const WindowInputs& in);

}  // namespace awj::coupler
