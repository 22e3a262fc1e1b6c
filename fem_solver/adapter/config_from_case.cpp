#include "fem_solver/adapter/config_from_case.hpp"

#include <bit>

#include <map>
#include <memory>
#include <stdexcept>

#include "fem_solver/cylinder_mesher.hpp"
#include "fem_solver/gmsh_reader.hpp"

namespace awj::fem {
namespace {

Eigen::Vector3d vec(const cases::Vec3& v) { return {v.x(), v.y(), v.z()}; }

AxisSpec axis(const cases::Axis& a) {
  AxisSpec s;
  s.min = a.min();
  s.max = a.max();
  s.cells = a.cells();
  s.refined = a.has_focus() && a.size_ratio() > 1;
  s.focus = a.has_focus() ? a.focus() : 0.0;
  s.size_ratio = a.size_ratio();
  return s;
}

CylinderSpec cylinder(const cases::CylinderMesh& c) {
  CylinderSpec s;
  s.radius = c.radius();
  s.length = c.length();
  s.core_cells = c.core_cells();
  s.ring_cells = c.ring_cells();
  s.axial_cells = c.axial_cells();
  s.quarter = c.quarter();
  return s;
}

// The mesh a case gives instead of the box, and the node groups of a Gmsh file.
std::map<std::string, std::vector<int>> given_mesh(const cases::FemCase& c, Config& k) {
  if (c.has_cylinder()) k.hex_mesh = std::make_shared<const Mesh>(build_cylinder_mesh(cylinder(c.cylinder())));
  if (!c.has_gmsh()) return {};
  // The mesh travels in the case when the coupler sent it (Welcome): then no
  // file is read on this machine.
  GmshMesh g = c.gmsh().has_content() ? parse_gmsh(c.gmsh().content(), c.gmsh().file(), c.gmsh().scale())
                                      : read_gmsh(c.gmsh().file(), c.gmsh().scale());
  k.hex_mesh = std::make_shared<const Mesh>(std::move(g.mesh));
  return std::move(g.node_groups);
}

std::vector<int> group_nodes(const std::map<std::string, std::vector<int>>& groups, const cases::FemCase& c,
                             int i) {
  const std::string& name = c.fixed(i).group();
  const auto it = groups.find(name);
  if (it != groups.end()) return it->second;
  std::string known;
  for (const auto& [n, nodes] : groups) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("fem.fixed[" + std::to_string(i) + "].group = \"" + name +
                              "\": no physical surface of that name in " + c.gmsh().file() + "; it has: " +
                              (known.empty() ? "none" : known));
}

}  // namespace

Config config_from_case(const cases::FemCase& c) {
  Config k;
  k.material.density = c.material().density();
  k.material.young = c.material().young();
  k.material.poisson = c.material().poisson();
  if (c.has_plastic()) {
    PlasticKinematic& p = k.material.plastic;
    p.enabled = true;
    p.yield_stress = c.plastic().yield_stress();
    p.tangent_modulus = c.plastic().tangent_modulus();
    p.beta = c.plastic().beta();
    p.cs_c = c.plastic().cowper_symonds_c();
    p.cs_p = c.plastic().cowper_symonds_p();
    p.failure_strain = c.plastic().failure_strain();
    p.failure_principal_strain = c.plastic().failure_principal_strain();
  }
  if (c.has_johnson_cook()) {
    // The case reader has filled the defaults (protocol/case_checks_fem.cpp).
    const cases::JohnsonCook& in = c.johnson_cook();
    JohnsonCook& j = k.material.johnson_cook;
    j.enabled = true;
    j.a = in.a(), j.b = in.b(), j.n = in.n(), j.c = in.c(), j.m = in.m();
    j.reference_strain_rate = in.reference_strain_rate();
    j.room_temperature = in.room_temperature();
    j.melt_temperature = in.melt_temperature();
    j.specific_heat = in.specific_heat();
    j.taylor_quinney = in.taylor_quinney();
    j.d1 = in.d1(), j.d2 = in.d2(), j.d3 = in.d3(), j.d4 = in.d4(), j.d5 = in.d5();
    j.regularisation_length = in.regularisation_length();
    j.regularisation_exponent = in.regularisation_exponent();
  }
  if (c.has_mesh()) k.mesh = {axis(c.mesh().x()), axis(c.mesh().y()), axis(c.mesh().z())};
  const auto groups = given_mesh(c, k);
  for (const auto& f : c.fixed()) {
    FixedNodes n;
    n.region.lo = vec(f.region().lo());
    n.region.hi = vec(f.region().hi());
    if (f.has_group()) n.nodes = group_nodes(groups, c, static_cast<int>(k.fixed.size()));
    n.x = f.x();
    n.y = f.y();
    n.z = f.z();
    k.fixed.push_back(n);
  }
  for (const auto& w : c.wall()) k.walls.push_back({vec(w.point()), vec(w.normal()).normalized()});
  for (const auto& f : c.non_reflecting()) {
    FaceSet set;
    set.region.lo = vec(f.region().lo());
    set.region.hi = vec(f.region().hi());
    k.non_reflecting.push_back(set);
  }
  k.initial_velocity = vec(c.initial_velocity());
  for (const auto& r : c.initial_velocity_region()) {
    VelocityRegion region;
    region.region.lo = vec(r.region().lo());
    region.region.hi = vec(r.region().hi());
    region.velocity = vec(r.velocity());
    k.initial_velocity_regions.push_back(region);
  }
  k.hourglass_coefficient = c.hourglass_coefficient();
  k.full_integration = c.has_full_integration();
  for (const auto& r : c.full_integration().region()) {
    Box box;
    box.lo = vec(r.lo());
    box.hi = vec(r.hi());
    k.full_integration_regions.push_back(box);
  }
  k.time_step_scale = c.time_step_scale();
  // max_ratio = 2^max_time_level (the case reader has checked it is one).
  if (c.has_mixed_time_integration())
    k.max_time_level = std::countr_zero(static_cast<unsigned>(c.mixed_time_integration().max_ratio()));
  if (c.has_penetration()) {
    // The case reader has made direction unit and profile_direction unit and
    // perpendicular to it (protocol/case_checks.cpp).
    const cases::PenetrationProbe& p = c.penetration();
    k.penetration = PenetrationProbe{vec(p.entry()), vec(p.direction()), vec(p.profile_direction()),
                                     p.profile_half_width(), p.profile_points(), p.footprint_radius()};
  }
  return k;
}

}  // namespace awj::fem
