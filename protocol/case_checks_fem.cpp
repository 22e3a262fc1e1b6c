// The FEM part of a case: material, plasticity, the mesh (box, cylinder or
// Gmsh file), fixed nodes, walls, non-reflecting faces, initial velocities
// and the depth-of-penetration probe. The physical limits and why:
// protocol/case_limits.hpp.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "protocol/case_checker.hpp"
#include "protocol/case_checks_gmsh.hpp"
#include "protocol/case_limits.hpp"

namespace awj::protocol {

namespace gp = google::protobuf;
namespace {

const char* kContinuum = "below 1 um no continuum model holds";

// The smallest cell a mesh may have (protocol/case_limits.hpp).
void cell_at_least(const Checker& k, int line, const std::string& field, double value, double smallest,
                   const std::string& how, const std::string& fix) {
  if (smallest >= kMinLength) return;
  k.fail(line, field, show(value),
         "out of range: its smallest cells are about " + how + " = " + show(smallest) + " m, and " + kContinuum +
             ": " + fix);
}

void check_axis(const Checker& k, const Scope& mesh, const char* name) {
  Scope a = k.child(mesh, name, true, "Add e.g. '{ min: 0 max: 0.01 cells: 10 }'");
  const double lo = k.number(a, "min", position_range());
  const double hi = k.number(a, "max", Range{lo, true, kInf, false, "m; greater than min"}.physical(
                                           -kMaxLength, kMaxLength, "no scene reaches 100 m"));
  const double cells = k.number(a, "cells", between(1, 2000, "cells"));
  k.number(a, "size_ratio", between(1, 1000), 1.0);
  if (k.has(a, "focus")) k.number(a, "focus", between(lo, hi, "m; between min and max"));
  cell_at_least(k, k.line_of(a, "cells"), k.dotted(a, "cells"), cells,
                smallest_graded_cell(*dynamic_cast<const cases::Axis*>(a.msg)),
                "2 (max - min) / (cells x (1 + size_ratio))", "use fewer cells or a smaller size_ratio");
}

}  // namespace

double smallest_graded_cell(const cases::Axis& a) {
  return 2 * (a.max() - a.min()) / (a.cells() * (1 + a.size_ratio()));
}

namespace {

// A cylinder's cells: the core's a / core_cells (a = R n / (n + m), at most
// 0.6 R; fem_solver/cylinder_mesher.hpp), the ring's (R - a) / ring_cells and
// length / axial_cells.
void check_cylinder(const Checker& k, const Scope& c) {
  const double r = k.number(c, "radius", length_range());
  const double length = k.number(c, "length", length_range());
  double cells[3];
  const char* names[3] = {"core_cells", "ring_cells", "axial_cells"};
  for (int i = 0; i < 3; ++i) cells[i] = k.number(c, names[i], between(1, 2000, "cells"));
  if (!k.has(c, "quarter")) c.msg->GetReflection()->SetBool(c.msg, k.field(c, "quarter"), false);
  const double a = std::min(0.6 * r, r * cells[0] / (cells[0] + cells[1]));
  const double sizes[3] = {a / cells[0], (r - a) / cells[1], length / cells[2]};
  const char* how[3] = {"core half-width / core_cells", "(radius - core half-width) / ring_cells",
                        "length / axial_cells"};
  for (int i = 0; i < 3; ++i) {
    cell_at_least(k, k.line_of(c, names[i]), k.dotted(c, names[i]), cells[i], sizes[i], how[i],
                  "use fewer cells or a larger cylinder");
  }
}

/// Exactly one of mesh, gmsh, cylinder; returns the groups a fixed[].group may name.
MeshGroups check_fem_mesh(const Checker& k, const Scope& s) {
  std::vector<const char*> given;
  for (const char* m : {"mesh", "gmsh", "cylinder"})
    if (k.has(s, m)) given.push_back(m);
  if (given.empty()) {
    k.fail(s.line, k.dotted(s, "mesh"), "",
           "missing. Add 'mesh { x { min: .. max: .. cells: .. } y { .. } z { .. } }', or "
           "'gmsh { file: \"NAME.msh\" }', or 'cylinder { radius: .. length: .. core_cells: .. ring_cells: .. "
           "axial_cells: .. }'");
  }
  if (given.size() > 1) {
    k.fail(k.line_of(s, given[1]), k.dotted(s, given[1]), "",
           std::string("the case gives both '") + given[0] + "' and '" + given[1] +
               "': give exactly one of mesh, gmsh and cylinder");
  }
  const std::string which = given[0];
  if (which == "mesh") {
    Scope mesh = k.child(s, "mesh", true);
    for (const char* axis : {"x", "y", "z"}) check_axis(k, mesh, axis);
    return {};
  }
  if (which == "cylinder") {
    check_cylinder(k, k.child(s, "cylinder", true));
    return {};
  }
  Scope g = k.child(s, "gmsh", true);
  const gp::FieldDescriptor* file = k.field(g, "file");
  const std::string given_path = g.msg->GetReflection()->GetString(*g.msg, file);
  if (!k.has(g, "file") || given_path.empty()) {
    k.fail(g.line, k.dotted(g, "file"), "", "missing. Add 'file: \"NAME.msh\"' (relative to the case file's folder)");
  }
  if (k.has(g, "content")) {
    k.fail(k.line_of(g, "content"), k.dotted(g, "content"), "",
           "is filled by the coupler with the file's text for the Welcome; a case names the file only: remove it");
  }
  // The path is resolved from the case file's folder; the coupler, which
  // reads the case, sends the file's text with it (Welcome), so that
  // fem_solver reads no file on its own machine.
  namespace fs = std::filesystem;
  const fs::path absolute = fs::absolute(fs::path(k.file()).parent_path() / given_path).lexically_normal();
  g.msg->GetReflection()->SetString(g.msg, file, absolute.string());
  k.number(g, "scale", positive("1e-3 for a mesh in mm").physical(1e-9, 1e3, "from a mesh in nm to one in km"), 1.0);
  return scan_gmsh(k, g);
}

/// fixed[].group: a named physical surface of the Gmsh mesh; exactly one of
/// region and group. Returns whether the entry uses a group.
bool check_fixed_group(const Checker& k, const Scope& f, const MeshGroups& groups) {
  const bool has_group = k.has(f, "group");
  if (has_group && k.has(f, "region")) {
    k.fail(k.line_of(f, "group"), k.dotted(f, "group"), "",
           "the entry gives both 'region' and 'group': give exactly one of them");
  }
  if (!has_group) return false;
  const std::string name = f.msg->GetReflection()->GetString(*f.msg, k.field(f, "group"));
  const std::string shown = "\"" + name + "\"";
  if (!groups.gmsh) {
    k.fail(k.line_of(f, "group"), k.dotted(f, "group"), shown,
           "a group names a Gmsh physical surface, and this case has no 'gmsh' mesh. Select the nodes "
           "with 'region { lo { .. } hi { .. } }'");
  }
  std::string surfaces;
  for (const auto& [dim, n] : groups.named) {
    if (n == name && dim == 2) return true;
    if (n == name) {
      k.fail(k.line_of(f, "group"), k.dotted(f, "group"), shown,
             "is a physical group of dimension " + std::to_string(dim) + " in " + groups.file +
                 "; fixed nodes take a physical surface (dimension 2)");
    }
    if (dim == 2) surfaces += (surfaces.empty() ? "" : ", ") + n;
  }
  k.fail(k.line_of(f, "group"), k.dotted(f, "group"), shown,
         "no physical surface of that name in " + groups.file + "; it has: " +
             (surfaces.empty() ? "none" : surfaces) + ". Use one of them, or add 'Physical Surface(" + shown +
             ") = {..};' to the .geo");
}

/// fem.non_reflecting[]: a region with lo <= hi (a plane is allowed) that,
/// on a box mesh, reaches a side of the box; the solver refuses a region that
/// still holds no whole exterior face.
void check_non_reflecting(const Checker& k, const Scope& fem, const Scope& f) {
  const Corners corners =
      check_region(k, f, "region", "Add 'region { lo { x: .. y: .. z: .. } hi { .. } }' around the faces", true);
  const double* lo = corners.lo;
  const double* hi = corners.hi;
  const Scope box = k.child(f, "region", false);
  const auto* c = dynamic_cast<const cases::FemCase*>(fem.msg);
  if (c == nullptr || !c->has_mesh()) return;
  const cases::Axis* axes[3] = {&c->mesh().x(), &c->mesh().y(), &c->mesh().z()};
  double extent = 0;
  for (const cases::Axis* a : axes) extent = std::max(extent, a->max() - a->min());
  const double tol = 1e-9 * extent;  // as the solver selects nodes
  bool overlaps = true, on_side = false;
  for (int d = 0; d < 3; ++d) {
    overlaps = overlaps && lo[d] <= axes[d]->max() + tol && hi[d] >= axes[d]->min() - tol;
    for (double side : {axes[d]->min(), axes[d]->max()}) on_side = on_side || (lo[d] <= side + tol && hi[d] >= side - tol);
  }
  if (!overlaps || !on_side) {
    std::ostringstream mesh;
    mesh.precision(6);
    for (int d = 0; d < 3; ++d) mesh << (d ? " x " : "") << "[" << axes[d]->min() << ", " << axes[d]->max() << "]";
    // Either the region or the mesh may be the one to change: name both.
    const Scope m = k.child(fem, "mesh", false);
    mesh << " (";
    const char* names[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d) mesh << (d ? "; " : "") << k.dotted(m, names[d]) << ", line " << k.line_of(m, names[d]);
    mesh << ")";
    k.fail(box.line, box.path, "lo (" + show(lo[0]) + ", " + show(lo[1]) + ", " + show(lo[2]) + "), hi (" + show(hi[0]) +
               ", " + show(hi[1]) + ", " + show(hi[2]) + ")",
           "holds no exterior face of the mesh box " + mesh.str() +
               ": a face is chosen when its four nodes lie inside; let the region reach a side, e.g. lo.z = hi.z = " +
               show(axes[2]->min()) + " for the bottom");
  }
}

/// fem.initial_velocity_region[]: a region with lo <= hi (a plane is allowed)
/// and the velocity its nodes start with; the solver refuses a region that
/// holds no node.
void check_velocity_region(const Checker& k, const Scope& f) {
  check_region(k, f, "region", "Add 'region { lo { x: .. y: .. z: .. } hi { .. } }' around the nodes", true);
  k.vec3(f, "velocity", true, velocity_range());
}

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// fem.penetration: where the depth of penetration is measured
/// (fem_solver/penetration.hpp). Completes direction to a unit vector and
/// profile_direction to the unit vector perpendicular to it (Gram-Schmidt).
void check_penetration(const Checker& k, const Scope& fem) {
  if (!k.has(fem, "penetration")) return;
  Scope p = k.child(fem, "penetration", false);
  k.vec3(p, "entry", true, position_range());
  std::array<double, 3> d = direction(k, p, "direction", {0, 0, -1});
  std::array<double, 3> a = direction(k, p, "profile_direction", {1, 0, 0});
  const double nd = std::sqrt(dot(d, d)), na = std::sqrt(dot(a, a));
  for (double& c : d) c /= nd;
  for (double& c : a) c /= na;
  const double cosine = dot(d, a);
  if (!(std::abs(cosine) < 0.99)) {
    const Scope v = k.child(p, "profile_direction", false);
    const auto& given = *dynamic_cast<const cases::Vec3*>(v.msg);
    k.fail(v.line, v.path, show(std::array<double, 3>{given.x(), given.y(), given.z()}),
           "nearly parallel to direction (|cos| = " + show(std::abs(cosine)) +
               "; it must be < 0.99): give the profile's axis across the jet, e.g. { x: 1 y: 0 z: 0 } for a "
               "jet along z");
  }
  // Gram-Schmidt: the part of a perpendicular to d, then unit.
  for (int i = 0; i < 3; ++i) a[i] -= cosine * d[i];
  const double na_perp = std::sqrt(dot(a, a));
  for (double& c : a) c /= na_perp;
  auto* m = dynamic_cast<cases::PenetrationProbe*>(p.msg);
  m->mutable_direction()->set_x(d[0]), m->mutable_direction()->set_y(d[1]), m->mutable_direction()->set_z(d[2]);
  auto* across = m->mutable_profile_direction();
  across->set_x(a[0]), across->set_y(a[1]), across->set_z(a[2]);
  k.number(p, "profile_half_width", length_range(), 2e-3);
  k.number(p, "profile_points", between(2, 10000, "points"), 41.0);
  k.zero_or_number(p, "footprint_radius", length_range(), 0.0);
}

// The dilatational wave speed of an isotropic elastic solid.
double p_wave_speed(double density, double young, double poisson) {
  return std::sqrt(young * (1 - poisson) / (density * (1 + poisson) * (1 - 2 * poisson)));
}

/// fem.johnson_cook (fem_solver/johnson_cook.hpp), refused beside fem.plastic.
/// Defaults: Armco iron, flow from Johnson & Cook 1983, fracture from Johnson
/// & Cook 1985 (no Johnson-Cook set for AISI 1018 was found); c_p 447 J/(kg K),
/// Armco iron at 300 K (Incropera & DeWitt, Table A.1); Taylor-Quinney 0.9
/// (Taylor & Quinney 1934).
void check_johnson_cook(const Checker& k, const Scope& fem) {
  if (!k.has(fem, "johnson_cook")) return;
  if (k.has(fem, "plastic")) {
    k.fail(k.line_of(fem, "johnson_cook"), k.dotted(fem, "johnson_cook"), "",
           "the case gives both 'plastic' (line " + std::to_string(k.line_of(fem, "plastic")) +
               ") and 'johnson_cook': the target takes one plasticity model; remove one of them");
  }
  Scope j = k.child(fem, "johnson_cook", false);
  k.number(j, "a", positive("Pa").physical(kMinYield, kMaxYield, "from lead (5 MPa) to maraging steel (2.5 GPa)"),
           175e6);
  k.number(j, "b", non_negative("Pa").physical(0, kMaxYield, "10 GPa is above any metal"), 380e6);
  const char* fits = "fits of metals lie well inside (protocol/case_limits.hpp)";
  k.number(j, "n", positive("").physical(0, kMaxJohnsonCookN, fits), 0.32);
  k.number(j, "c", non_negative("").physical(0, kMaxJohnsonCookC, fits), 0.060);
  k.number(j, "m", positive("").physical(0, kMaxJohnsonCookM, fits), 0.55);
  k.number(j, "reference_strain_rate",
           positive("1/s").physical(kMinStrainRate, kMaxStrainRate, "from creep-slow tests to beyond Hopkinson bars"),
           1.0);
  const char* hottest = "tungsten, the metal that melts highest, melts at 3695 K";
  const double room = k.number(j, "room_temperature", positive("K").physical(kMinTemperature, kMaxTemperature, hottest),
                               293.0);
  k.number(j, "melt_temperature",
           Range{room, true, kInf, false, "K; above room_temperature"}.physical(kMinTemperature, kMaxTemperature, hottest),
           1811.0);
  k.number(j, "specific_heat",
           positive("J/(kg K)").physical(kMinSpecificHeat, kMaxSpecificHeat, "from lead (129) to lithium (3580)"), 447.0);
  k.number(j, "taylor_quinney", between(0, 1, "share of the plastic work that heats; 0 = no heating"), 0.9);
  const char* names[5] = {"d1", "d2", "d3", "d4", "d5"};
  const double fallback[5] = {-2.20, 5.43, -0.47, 0.016, 0.63};
  double d[5];
  for (int i = 0; i < 5; ++i) {
    d[i] = k.number(j, names[i],
                    any("").physical(-kMaxJohnsonCookD, kMaxJohnsonCookD,
                                     "the fits of Johnson & Cook 1985 stay below 6; beyond 100 exp(D3 sigma*) overflows"),
                    fallback[i]);
  }
  // Uniaxial tension (sigma* = 1/3) at the reference rate and room
  // temperature must leave a positive strain to fracture.
  const double tensile = d[0] + d[1] * std::exp(d[2] / 3.0);
  if (!(tensile > 0)) {
    k.fail(k.line_of(j, k.has(j, "d1") ? "d1" : k.has(j, "d2") ? "d2" : "d3"), j.path + ".d1, d2, d3",
           show(d[0]) + ", " + show(d[1]) + ", " + show(d[2]),
           "the fracture strain in uniaxial tension D1 + D2 exp(D3 / 3) = " + show(tensile) +
               " is not positive: every element would erode at its first plastic strain; check the constants' signs "
               "(Armco iron, Johnson & Cook 1985: -2.20, 5.43, -0.47)");
  }
  k.zero_or_number(j, "regularisation_length", length_range(), 0.0);
  k.number(j, "regularisation_exponent", between(0, 2, "k of (L_ref / L_e)^k; 1 = crack band, 0 = none"), 1.0);
}

void check_material(const Checker& k, const Scope& s) {
  // Defaults: AISI 1018, Wang et al. 2010, Table 3.
  Scope m = k.child(s, "material", false);
  const double rho = k.number(m, "density", density_range(), 7860.0);
  const double young = k.number(m, "young", positive("Pa").physical(kMinYoung, kMaxYoung,
                                                                     "from soft elastomers (0.1 MPa) to diamond (1.2 TPa)"),
                                210e9);
  const double poisson = k.number(m, "poisson", {-1, true, 0.5, true, ""}, 0.284);
  const double cp = p_wave_speed(rho, young, poisson);
  if (!(cp <= kMaxSoundSpeed)) {
    const char* driver = k.has(m, "poisson") ? "poisson" : k.has(m, "young") ? "young" : "density";
    k.fail(k.line_of(m, driver), m.path, "c_p = " + show(cp) + " m/s",
           "the wave speed sqrt(E (1 - nu) / (rho (1 + nu) (1 - 2 nu))) is faster than sound in any solid (diamond: "
           "18 km/s; the limit is 20 km/s): lower young or poisson, or raise density");
  }
  check_johnson_cook(k, s);
  if (!k.has(s, "plastic")) return;
  Scope pl = k.child(s, "plastic", false);
  k.number(pl, "yield_stress", positive("Pa").physical(kMinYield, kMaxYield, "from lead (5 MPa) to maraging steel (2.5 GPa)"),
           260e6);
  // Bilinear fit through the yield point (260 MPa at 260/210000 strain) and the
  // tensile strength 350 MPa at the failure strain 0.33 (Wang et al. 2010,
  // Table 3): 90 MPa / (0.33 - 0.00124) = 273.8 MPa.
  k.number(pl, "tangent_modulus", {0, false, young, true, "Pa; below young"}, 273.8e6);
  k.number(pl, "beta", between(0, 1), 0.0);
  const char* measured = "measured constants of metals: C 40-1e6 1/s, p 1-10";
  const double c = k.zero_or_number(pl, "cowper_symonds_c",
                                    any("1/s").physical(kMinCowperSymondsC, kMaxCowperSymondsC, measured), 0.0);
  const double p = k.zero_or_number(pl, "cowper_symonds_p",
                                    any("").physical(kMinCowperSymondsP, kMaxCowperSymondsP, measured), 0.0);
  if ((c > 0) != (p > 0)) {
    k.fail(pl.line, pl.path + ".cowper_symonds_c, cowper_symonds_p", show(c) + ", " + show(p),
           "give both (> 0) to scale the yield stress with the strain rate, or neither");
  }
  // Erosion: FS 0.33 is the failure strain of AISI 1018 (Wang et al. 2010, Table 3).
  const char* never = "no element reaches a strain of 100";
  k.number(pl, "failure_strain", non_negative("effective plastic strain; 0 = never erode").physical(0, kMaxStrain, never),
           0.33);
  k.number(pl, "failure_principal_strain", non_negative("principal log strain; 0 = off").physical(0, kMaxStrain, never),
           0.0);
}

// The longest update interval of the mixed time integration: a power of two
// (the levels' intervals must end together, fem_solver/time_levels.hpp), up
// to kMaxTimeLevel; not with rigid walls, whose contact needs every node's
// full step.
void check_mixed_time_integration(const Checker& k, const Scope& s) {
  if (!k.has(s, "mixed_time_integration")) return;
  const Scope m = k.child(s, "mixed_time_integration", false);
  const double ratio = k.number(m, "max_ratio", between(1, 64, "fine steps"), 8);
  const int r = static_cast<int>(ratio);
  if ((r & (r - 1)) != 0)
    k.fail(k.line_of(m, "max_ratio"), k.dotted(m, "max_ratio"), show(ratio),
           "not a power of two: every level's interval must end with the longest one. Use 1, 2, 4, 8, 16, 32 or 64");
  if (r > 1 && k.count(s, "wall") > 0)
    k.fail(k.line_of(m, "max_ratio"), k.dotted(m, "max_ratio"), show(ratio),
           "the mixed time integration does not take rigid walls (fem.wall): their contact needs every node's "
           "full step. Remove mixed_time_integration or the walls");
}

}  // namespace

void check_fem(const Checker& k, const Scope& s) {
  check_material(k, s);
  const MeshGroups groups = check_fem_mesh(k, s);
  for (int i = 0; i < k.count(s, "fixed"); ++i) {
    Scope f = k.element(s, "fixed", i);
    if (check_fixed_group(k, f, groups)) continue;
    Scope box = k.child(f, "region", true,
                        "Add 'region { lo { x: .. y: .. z: .. } hi { .. } }' or, on a 'gmsh' mesh, 'group: \"NAME\"'");
    k.vec3(box, "lo", true, position_range());
    k.vec3(box, "hi", true, position_range());
  }
  for (int i = 0; i < k.count(s, "wall"); ++i) {
    Scope w = k.element(s, "wall", i);
    k.vec3(w, "point", true, position_range());
    unit_direction(k, w, "normal");
  }
  for (int i = 0; i < k.count(s, "non_reflecting"); ++i) check_non_reflecting(k, s, k.element(s, "non_reflecting", i));
  k.vec3(s, "initial_velocity", false, velocity_range());
  for (int i = 0; i < k.count(s, "initial_velocity_region"); ++i)
    check_velocity_region(k, k.element(s, "initial_velocity_region", i));
  // Flanagan-Belytschko viscous form: above 0.15 may destabilise (LS-DYNA manual, *HOURGLASS).
  k.number(s, "hourglass_coefficient", between(0, 0.15), 0.1);
  if (k.has(s, "full_integration")) {
    const Scope full = k.child(s, "full_integration", false);
    for (int i = 0; i < k.count(full, "region"); ++i) check_box_corners(k, k.element(full, "region", i), false);
  }
  k.number(s, "time_step_scale", step_fraction(), 0.9);
  check_mixed_time_integration(k, s);
  check_penetration(k, s);
}

}  // namespace awj::protocol
