#pragma once
// How the coupler sizes each window (docs/protocol.md, "Windows").
//
// window = min(scale * base, approach limit, region reach, stiffness limit,
// max_window), then planned against the time left, where
//  - base is the largest (default) or smallest stable step the participants
//    report: with the largest, the participant with the smaller step sub-cycles;
//  - the approach limit keeps the contact tunnel-free: a particle may close at
//    most `approach_fraction` of its contact radius in one window,
//    dt <= f min_i r_i / (|v_i| + v_surface);
//  - the stiffness limit keeps every penalty spring explicit-stable with a
//    margin of 4, k dt^2 / m* <= 1 (central differences are stable up to 4;
//    LS-DYNA Theory Manual, contact time-step control; OpenRadioss takes the
//    nodal step with the contact stiffness included), for the springs in
//    contact and for the stiffness a particle will need when it arrives
//    (PenaltyContact::time_scales).
// However the base is chosen, no participant sub-cycles more than
// kMaxSubcycles of the smallest stable step in one window: a participant
// without a stable step of its own (a rigid body) reports a large one, and a
// window of the whole run would leave the other computing for minutes
// between two messages, past every silence timeout.
// The end is planned as the FEM solver plans its steps: when less than two
// windows are left, the rest is split evenly, so the last window is never a
// sliver (at least half the one before unless a physical limit shrank it).
#include <string>
#include <vector>

namespace awj::coupler {

inline constexpr double kMaxSubcycles = 1000;

struct WindowPolicy {
  bool largest_base = true;
  double scale = 1.0;
  double max_window = 0.0;  // 0: none
  double approach_fraction = 0.5;
};

struct WindowInputs {
  std::vector<double> stable_steps;  // one per participant, s
  // min over the particles sent of r_i / (|v_i| + v_surface): the time to
  // close one contact radius (s; 0: no particles that could touch).
  double approach_time = 0.0;
  // The largest window for which every penalty spring, in contact or to
  // come, keeps k dt^2 / m* <= 1 (s; 0: none).
  double stiffness_time = 0.0;
  // The time the fastest particle needs to cross the margin of the region
  // the particles were last sent from, less the contact reach 2 r_max (s; 0:
  // every particle was sent): a particle outside it must not reach the
  // surface unseen within the window.
  double region_time = 0.0;
  double time_left = 0.0;  // end time - now, s
};

struct WindowChoice {
  double window;
  // The window before the contact stiffness and the end time shortened it:
  // what the SOFT=1 stiffness s m*/dt^2 of a new contact is taken from, so
  // that the stiffness does not follow the windows it shortens.
  double reference;
  // "stable step", "sub-cycling", "contact approach", "region reach", "contact stiffness", "max_window",
  // "end time" (the rest taken whole) or "end time, split evenly".
  std::string limited_by;
};

WindowChoice choose_window(const WindowPolicy& policy, const WindowInputs& in);

}  // namespace awj::coupler
