// The SPH part of a case: materials, numerics, jets, inlets, cutting
// conditions, blocks, walls and the scene around them. The physical limits
// and why: protocol/case_limits.hpp.
#include <algorithm>
#include <cmath>

#include "protocol/case_checker.hpp"
#include "protocol/case_limits.hpp"

namespace awj::protocol {
namespace {

Range contact_diameter() {
  return any("m; 0 = the lattice spacing").physical(kMinLength, kMaxParticleDiameter, "no particle is above 0.1 m");
}

Range tension_cutoff() { return {-kInf, false, 0, false, "Pa"}; }

void check_sph_materials(const Checker& k, const Scope& s) {
  Scope water = k.child(s, "water", false);
  auto* refl = water.msg->GetReflection();
  if (!k.has(water, "name")) refl->SetString(water.msg, k.field(water, "name"), "water");
  // Defaults: water, Wang et al. 2010, Table 2.
  Scope eos = k.child(water, "eos", false);
  const char* constants = "the Mie-Gruneisen constants of liquids and metals are below 4";
  const char* curvature = "the cubic shock fits of liquids and metals stay within +-20";
  k.number(eos, "rho0", density_range(), 1000.0);
  k.number(eos, "c0", sound_speed_range(), 1480.0);
  k.number(eos, "gamma0", non_negative("").physical(0, kMaxGruneisen, constants), 0.4934);
  k.number(eos, "a", non_negative("").physical(0, kMaxGruneisen, constants), 1.397);
  k.number(eos, "s1", non_negative("").physical(0, kMaxShockSlope, constants), 2.56);
  k.number(eos, "s2", any("").physical(-kMaxShockCurvature, kMaxShockCurvature, curvature), -1.986);
  k.number(eos, "s3", any("").physical(-kMaxShockCurvature, kMaxShockCurvature, curvature), 0.2286);
  k.number(water, "pressure_cutoff", tension_cutoff(), -1e300);
  k.zero_or_number(water, "particle_diameter", contact_diameter(), 0.0);
  if (!k.has(s, "abrasive")) return;
  // Defaults: dry #80 garnet, 4100 kg/m^3; C0 = 9030 m/s (Wang et al. 2010, after Eq. 16).
  Scope a = k.child(s, "abrasive", false);
  if (!k.has(a, "name")) a.msg->GetReflection()->SetString(a.msg, k.field(a, "name"), "abrasive");
  k.number(a, "solid_density", density_range(), 4100.0);
  k.number(a, "moisture_fraction", {0, false, 1, true, ""}, 0.0);
  k.number(a, "moisture_density", density_range(), 1000.0);
  k.number(a, "sound_speed", sound_speed_range(), 9030.0);
  k.number(a, "pressure_cutoff", tension_cutoff(), -1e300);
  k.zero_or_number(a, "particle_diameter", contact_diameter(), 0.0);
  k.zero_or_number(a, "grain_diameter",
                   any("m; 0 = SPH particles").physical(kMinGrainDiameter, kMaxGrainDiameter,
                                                        "waterjet abrasives are grits #220-#16, 0.06-1.2 mm"),
                   0.0);
}

// Abrasive grains (sph_solver/grain_forces.cpp) are point particles in the
// water's kernel: no larger than its smoothing length h (Robinson, Ramaioli &
// Luding 2014), outside walls and XSPH.
void check_grains(const Checker& k, const Scope& s) {
  if (!k.has(s, "abrasive")) return;
  const Scope a = k.child(s, "abrasive", false);
  const double d = dynamic_cast<const cases::AbrasiveMaterial*>(a.msg)->grain_diameter();
  if (!(d > 0.0)) return;
  const auto& sph = *dynamic_cast<const cases::SphCase*>(s.msg);
  const double h_over_spacing = sph.numerics().h_over_spacing();
  const std::string why = " (sph.abrasive.grain_diameter " + show(d) + " m)";
  auto smaller_than_h = [&](const Scope& owner, double spacing) {
    if (spacing * h_over_spacing >= d) return;
    k.fail(k.line_of(owner, "spacing"), k.dotted(owner, "spacing"), show(spacing),
           "too fine for the grains" + why + ": a grain must be no larger than the water's smoothing length h = " +
               show(h_over_spacing) + " x spacing = " + show(spacing * h_over_spacing) +
               " m. Use a spacing of at least " + show(d / h_over_spacing) + " m, or smaller grains");
  };
  for (int i = 0; i < k.count(s, "jet"); ++i) {
    Scope j = k.element(s, "jet", i);
    smaller_than_h(j, dynamic_cast<const cases::JetColumn*>(j.msg)->spacing());
  }
  for (int i = 0; i < k.count(s, "inlet"); ++i) {
    Scope j = k.element(s, "inlet", i);
    smaller_than_h(j, dynamic_cast<const cases::JetInlet*>(j.msg)->spacing());
  }
  if (k.has(s, "cutting")) {
    Scope c = k.child(s, "cutting", false);
    smaller_than_h(c, dynamic_cast<const cases::CuttingConditions*>(c.msg)->spacing());
  }
  if (k.count(s, "wall") > 0) {
    k.fail(k.line_of(s, "wall", 0), k.dotted(s, "wall"), "", "grains do not interact with SPH walls" + why + ": leave the walls or grain_diameter out");
  }
  const Scope num = k.child(s, "numerics", false);
  if (sph.numerics().xsph() > 0.0) {
    k.fail(k.line_of(num, "xsph"), k.dotted(num, "xsph"), show(sph.numerics().xsph()),
           "XSPH would move the grains with the water" + why + ": set xsph to 0");
  }
}

void check_sph_numerics(const Checker& k, const Scope& s) {
  Scope num = k.child(s, "numerics", false);
  k.number(num, "h_over_spacing", between(1.0, 3.0), 1.3);
  // Kick-drift-kick with the rates at the predicted velocity: on the coupled
  // jet_on_plate the energy residual is 0.2 % at 0.5, 0.9 % at 0.6, 5.7 % at
  // 0.7 and 73 % at 1.0 (docs/stability.md), so above 0.5 the run is refused.
  k.number(num, "cfl", Range{0, true, kMaxSphCfl, false, ""}.physical(
                           kMinStepFraction, kMaxSphCfl, "above 0.5 the jet makes energy: 5.7 % at 0.7, 73 % at 1"),
           0.2);
  k.number(num, "alpha", between(0, 10), 1.0);
  k.number(num, "beta", between(0, 10), 2.0);
  k.number(num, "density_diffusion", between(0, 1), 0.0);
  k.number(num, "xsph", between(0, 1), 0.0);
  // Chrono::FSI documents A in 1 to 6 (its shifting_diffusion_A, default 2);
  // on jet_on_wall at alpha 0.01 the force is +2.2 % at 2, +3.3 % at 3,
  // +6.4 % at 4 and +6.7 % at 6 (docs/cases.md), so above 2 it is refused.
  k.number(num, "shifting",
           between(0, 6).physical(0, kMaxShifting, "above 2 the jet on a wall pushes 3.3 % too hard at 3, 6.4 % at 4"),
           0.0);
  // LS-DYNA *SECTION_SPH defaults HMIN 0.2, HMAX 2.0. With h ~ rho^(-1/3),
  // h = 0.1 h0 is a thousandfold compression, which no liquid or solid takes.
  k.number(num, "hmin", Range{0, true, 1, false, ""}.physical(0.1, 1, "0.1 h0 is a thousandfold compression"), 0.2);
  k.number(num, "hmax", between(1, 10), 2.0);
  // A tolerance of 1 m/s lets a ballistic water particle miss a pressure of
  // rho c dv = 1.5 MPa: beyond it the skip would change the answer.
  if (k.has(num, "ballistic_skip"))
    k.number(k.child(num, "ballistic_skip", false), "velocity_tolerance", between(0, 1, "m/s"), 0.0);
}

// The abrasive share of a jet needs an abrasive material.
void require_abrasive(const Checker& k, const Scope& sph, const Scope& s, const char* name, double value) {
  if (value > 0 && !k.has(sph, "abrasive")) {
    k.fail(k.line_of(s, name), k.dotted(s, name), show(value), "needs an abrasive material: add 'abrasive { }' to the sph part");
  }
}

// A lattice spacing at most `limit`, the value of field `limit_field` of s
// (a diameter, a length), so that the lattice holds particles at all. The
// message names that field's line too: either may be the one to change.
void spacing_within(const Checker& k, const Scope& s, double spacing, double limit, const std::string& what,
                    const char* limit_field) {
  if (spacing <= limit) return;
  k.fail(k.line_of(s, "spacing"), k.dotted(s, "spacing"), show(spacing),
         "out of range: the particle spacing must not exceed the " + what + " " + show(limit) + " m (" +
             k.dotted(s, limit_field) + ", line " + std::to_string(k.line_of(s, limit_field)) + ")");
}

Range speed() { return non_negative("m/s").physical(0, kMaxSpeed, "the fastest waterjets leave at 1.2 km/s"); }
Range mass_flow(double lo) {
  return non_negative("kg/s").physical(lo, kMaxMassFlow, "the largest cutting pumps pass 0.1 kg/s");
}

void check_jet_columns(const Checker& k, const Scope& s) {
  for (int i = 0; i < k.count(s, "jet"); ++i) {
    Scope j = k.element(s, "jet", i);
    k.vec3(j, "tip", true, position_range());
    unit_direction(k, j, "direction");
    const double d = k.number(j, "diameter", length_range());
    const double length = k.number(j, "length", length_range());
    k.number(j, "speed", speed());
    const double dp = k.number(j, "spacing", length_range());
    spacing_within(k, j, dp, d, "jet diameter", "diameter");
    spacing_within(k, j, dp, length, "jet length", "length");
    require_abrasive(k, s, j, "abrasive_volume_fraction", k.number(j, "abrasive_volume_fraction", {0, false, 1, true, ""}, 0.0));
    k.vec3(j, "traverse_velocity", false, velocity_range());
  }
}

void check_inlets(const Checker& k, const Scope& s) {
  for (int i = 0; i < k.count(s, "inlet"); ++i) {
    Scope j = k.element(s, "inlet", i);
    k.vec3(j, "centre", true, position_range());
    unit_direction(k, j, "direction");
    k.number(j, "speed", positive("m/s").physical(kMinInletSpeed, kMaxSpeed,
                                                  "the fastest waterjets leave at 1.2 km/s; below 0.1 m/s no jet flows"));
    const double dp = k.number(j, "spacing", length_range());
    k.number(j, "water_mass_flow", Range{0, true, kInf, false, "kg/s"}.physical(kMinMassFlow, kMaxMassFlow,
                                                                               "the largest cutting pumps pass 0.1 kg/s"));
    require_abrasive(k, s, j, "abrasive_mass_flow", k.number(j, "abrasive_mass_flow", mass_flow(0), 0.0));
    if (k.has(j, "diameter")) spacing_within(k, j, dp, k.number(j, "diameter", length_range()), "inlet diameter", "diameter");
    k.vec3(j, "traverse_velocity", false, velocity_range());
    if (k.has(j, "stop_time")) {
      k.number(j, "stop_time", non_negative("s").physical(0, kMaxTime, "no run is longer than 10 s; leave it out for never"));
    }
  }
}

void check_cutting(const Checker& k, const Scope& s) {
  if (!k.has(s, "cutting")) return;
  // Defaults: Wang et al. 2010, Table 1 and sect. 4; coefficients: jet_conditions.hpp.
  Scope c = k.child(s, "cutting", false);
  k.number(c, "pump_pressure", positive("Pa").physical(kMinPumpPressure, kMaxPumpPressure,
                                                       "cutting pumps deliver up to 690 MPa; below 1 MPa nothing is cut"));
  const Range nozzle = length_range().physical(kMinLength, kMaxNozzleDiameter, "cutting heads' nozzles are 0.1-2 mm");
  k.number(c, "orifice_diameter", nozzle, 0.33e-3);
  const double tube = k.number(c, "mixing_tube_diameter", nozzle, 1.02e-3);
  require_abrasive(k, s, c, "abrasive_mass_flow", k.number(c, "abrasive_mass_flow", mass_flow(0), 2.56e-3));
  // Measured on waterjet heads (Momber & Kovacevic 1998): Cv 0.9-0.99 and
  // Cd 0.6-0.75 of the orifice, eta 0.6-0.85 of the mixing tube.
  const char* measured = "waterjet heads measure Cv 0.9-0.99, Cd 0.6-0.75, eta 0.6-0.85";
  const double cv = k.number(c, "velocity_coefficient", Range{0, true, 1, false, ""}.physical(0.5, 1, measured), 0.98);
  k.number(c, "discharge_coefficient",
           Range{0, true, cv, false, "; at most velocity_coefficient"}.physical(std::min(0.3, cv), cv, measured), 0.7);
  k.number(c, "momentum_transfer_efficiency", Range{0, true, 1, false, ""}.physical(0.1, 1, measured), 0.8);
  k.number(c, "traverse_speed", non_negative("m/s").physical(0, kMaxTraverseSpeed, "cutting heads traverse at m/min"),
           23e-3 / 60.0);
  unit_direction(k, c, "traverse_direction", std::array<double, 3>{1, 0, 0});
  k.vec3(c, "nozzle_exit", true, position_range());
  unit_direction(k, c, "direction");
  const double length = k.number(c, "column_length", length_range(), 76e-3);
  const double dp = k.number(c, "spacing", length_range());
  if (dynamic_cast<const cases::CuttingConditions*>(c.msg)->form() == cases::CuttingConditions::COLUMN) {
    spacing_within(k, c, dp, tube, "column diameter", "mixing_tube_diameter");
    spacing_within(k, c, dp, length, "column length", "column_length");
  }
}

std::array<double, 3> vec(const cases::Vec3& v) { return {v.x(), v.y(), v.z()}; }

// A wall: its edges span a plane (a normal), and its lattice holds at least
// one particle along each.
void check_wall(const Checker& k, const Scope& w) {
  k.vec3(w, "origin", true, position_range());
  const auto& wall = *dynamic_cast<const cases::Wall*>(w.msg);
  auto norm = [](const std::array<double, 3>& a) { return std::hypot(a[0], a[1], a[2]); };
  for (const char* edge : {"edge_u", "edge_v"}) {
    k.vec3(w, edge, true, position_range(), true);
    const std::array<double, 3> e = vec(*dynamic_cast<const cases::Vec3*>(k.child(w, edge, false).msg));
    if (!(norm(e) >= kMinLength)) {
      k.fail(k.line_of(w, edge), k.dotted(w, edge), show(e),
             "out of range: its length " + show(norm(e)) + " m must be at least 1e-06 m: below 1 um no continuum model holds");
    }
  }
  const std::array<double, 3> u = vec(wall.edge_u()), v = vec(wall.edge_v());
  const std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double sine = norm(n) / (norm(u) * norm(v));
  if (!(sine >= 1e-3)) {
    k.fail(k.line_of(w, "edge_v"), k.dotted(w, "edge_v"), show(v),
           "parallel to edge_u (sine of the angle " + show(sine) +
               "; it must be >= 0.001): the two edges must span the wall's plane");
  }
  const bool u_shorter = norm(u) <= norm(v);
  spacing_within(k, w, k.number(w, "spacing", length_range()), std::min(norm(u), norm(v)), "shorter edge",
                 u_shorter ? "edge_u" : "edge_v");
}

void check_sph_scene(const Checker& k, const Scope& s) {
  for (int i = 0; i < k.count(s, "block"); ++i) {
    Scope b = k.element(s, "block", i);
    const Corners box = check_region(k, b, "region", "Add 'region { lo { x: .. y: .. z: .. } hi { .. } }'", false);
    const double side = std::min({box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]});
    spacing_within(k, b, k.number(b, "spacing", length_range()), side, "shortest side of the region", "region");
    k.vec3(b, "velocity", false, velocity_range());
  }
  for (int i = 0; i < k.count(s, "wall"); ++i) check_wall(k, k.element(s, "wall", i));
  if (k.has(s, "region_of_interest")) check_box(k, s, "region_of_interest");
  auto* refl = s.msg->GetReflection();
  if (!k.has(s, "seed")) refl->SetUInt64(s.msg, k.field(s, "seed"), 1);
  k.vec3(s, "gravity", false, any("m/s^2").physical(-kMaxAcceleration, kMaxAcceleration, "100 g; these scenes use 1 g"));
  k.number(s, "gravity_ramp_time", non_negative("s").physical(0, kMaxTime, "no run is longer than 10 s"), 0.0);
}

}  // namespace

void check_sph(const Checker& k, const Scope& s) {
  check_sph_materials(k, s);
  check_sph_numerics(k, s);
  if (k.count(s, "jet") + k.count(s, "inlet") + k.count(s, "block") == 0 && !k.has(s, "cutting")) {
    k.fail(s.line, k.dotted(s, "jet"), "",
           "missing: the SPH part needs particles: at least one 'jet { ... }', 'inlet { ... }', 'block { ... }' or a 'cutting { ... }'");
  }
  check_jet_columns(k, s);
  check_inlets(k, s);
  check_cutting(k, s);
  check_sph_scene(k, s);
  check_grains(k, s);
}

}  // namespace awj::protocol
