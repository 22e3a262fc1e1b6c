#include "fem_solver/adapter/config_from_case.hpp"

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
  }
  k.mesh = {axis(c.mesh().x()), axis(c.mesh().y()), axis(c.mesh().z())};
  for (const auto& f : c.fixed()) {
    FixedNodes n;
    n.region.lo = vec(f.region().lo());
    n.region.hi = vec(f.region().hi());
    n.x = f.x();
    n.y = f.y();
    n.z = f.z();
    k.fixed.push_back(n);
  }
  for (const auto& w : c.wall()) k.walls.push_back({vec(w.point()), vec(w.normal()).normalized()});
  k.initial_velocity = vec(c.initial_velocity());
  k.hourglass_coefficient = c.hourglass_coefficient();
  k.time_step_scale = c.time_step_scale();
  return k;
}

}  // namespace awj::fem
