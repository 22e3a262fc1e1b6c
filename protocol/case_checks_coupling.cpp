// The coupling part of a case: the coupler's endpoint and timeouts, the
// penalty contact and the window policy.
#include "protocol/case_checker.hpp"
#include "protocol/case_limits.hpp"
#include "protocol/endpoint.hpp"

namespace awj::protocol {

void check_coupling(const Checker& k, const Scope& s) {
  const auto* ep = k.field(s, "endpoint");
  auto* refl = s.msg->GetReflection();
  if (!k.has(s, "endpoint")) refl->SetString(s.msg, ep, "tcp://127.0.0.1:5555");
  const std::string endpoint = refl->GetString(*s.msg, ep);
  if (const std::string why = endpoint_problem(endpoint); !why.empty()) {
    k.fail(k.line_of(s, "endpoint"), k.dotted(s, "endpoint"), "\"" + endpoint + "\"", why);
  }
  const Range timeout = positive("s").physical(kMinTimeout, kMaxTimeout,
                                               "under a second healthy runs stop; over a day is a hang");
  k.number(s, "join_timeout", timeout, 30.0);
  k.number(s, "silence_timeout", timeout, 60.0);
  k.number(s, "heartbeat_interval", positive("s").physical(kMinHeartbeat, kMaxHeartbeat,
                                                           "a peer is lost after 5 silent intervals; under 0.5 s a "
                                                           "loaded machine's delays end healthy runs"),
           1.0);
  Scope c = k.child(s, "contact", false);
  k.number(c, "penalty_scale", Range{0, true, 1, false, ""}.physical(kMinPenaltyScale, 1,
                                                                     "a thousandth of the stable stiffness stops nothing"),
           0.1);
  // Critically damped by default: water does not rebound from a wall. An
  // undamped spring bounces the first layer back, which the artificial
  // viscosity hides at alpha = 1 and which at alpha = 0.1 left the steady
  // force on jet_on_plate 6 % over rho A v^2 (docs/stability.md).
  k.number(c, "damping_ratio", between(0, 1), 1.0);
  k.number(c, "solid_damping_ratio", between(0, 1), 0.0);
  k.number(c, "friction", non_negative("").physical(0, kMaxFriction, "metals in contact reach 1.5"), 0.0);
  k.number(c, "approach_fraction", step_fraction(), 0.5);
  // The water's pressure held by the surface's tangent planes, mirrored in
  // the SPH sums (docs/protocol.md, "Surface support"). Off by default: it
  // holds a steady jet at low viscosity, but the first impact's wall
  // pressure overshoots with it (docs/stability.md).
  if (!k.has(c, "surface_support")) c.msg->GetReflection()->SetBool(c.msg, k.field(c, "surface_support"), false);
  // A particle larger than its faces spreads its reaction over the nodes
  // under it (coupler/contact/reaction_patch.hpp). On by default: as a point
  // load it followed the mesh (the coarse AWJM crater 0.19 -> 0.28 mm for
  // cells 1.5 times finer), spread it converges (0.125 -> 0.126 mm).
  if (!k.has(c, "spread_reaction")) c.msg->GetReflection()->SetBool(c.msg, k.field(c, "spread_reaction"), true);
  Scope w = k.child(s, "window", false);
  k.number(w, "scale", Range{0, true, 100, false, ""}.physical(kMinStepFraction, 100,
                                                               "below 0.01 it only multiplies the windows"),
           1.0);
  if (k.has(w, "max_window")) {
    k.number(w, "max_window", positive("s").physical(kMinWindow, kMaxTime, "below any stable step of an accepted lattice"));
  }  // The run-time guards (coupler/coupling/run_guards.hpp, docs/stability.md).
  Scope g = k.child(s, "guard", false);
  k.number(g, "energy_growth", Range{0, true, 1, false, ""}, 0.05);
  k.number(g, "particles_behind", between(0, 1e6), 0);
  k.number(g, "step_collapse", Range{0, true, 1, true, ""}, 1e-3);
  if (!k.has(g, "warn_only")) g.msg->GetReflection()->SetBool(g.msg, k.field(g, "warn_only"), false);
  if (k.has(s, "checkpoint")) {
    Scope p = k.child(s, "checkpoint", false);
    const double windows = k.number(p, "every_windows", between(0, 1e9), 0);
    const double seconds = k.number(p, "every_wall_seconds", between(0, 1e6, "s"), 0.0);
    if (windows == 0 && seconds == 0) {
      k.fail(k.line_of(s, "checkpoint"), k.dotted(s, "checkpoint"), "{}",
             "asks for checkpoints but gives no period; set every_windows or every_wall_seconds (or remove the block)");
    }
  }
}

}  // namespace awj::protocol
