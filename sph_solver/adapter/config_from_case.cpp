#include "sph_solver/adapter/config_from_case.hpp"

namespace awj::sph {
namespace {

Eigen::Vector3d vec(const cases::Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

Config config_from_case(const cases::SphCase& c) {
  Config k;
  const auto& eos = c.water().eos();
  k.material.name = c.water().name();
  k.material.eos = {eos.rho0(), eos.c0(), eos.gamma0(), eos.a(), eos.s1(), eos.s2(), eos.s3()};
  k.material.pressure_cutoff = c.water().pressure_cutoff();
  k.numerics.h_over_spacing = c.numerics().h_over_spacing();
  k.numerics.cfl = c.numerics().cfl();
  k.numerics.alpha = c.numerics().alpha();
  k.numerics.beta = c.numerics().beta();
  k.numerics.kernel = c.numerics().kernel() == cases::SphNumerics::WENDLAND_C2 ? Numerics::Kernel::WendlandC2
                                                                              : Numerics::Kernel::CubicSpline;
  k.numerics.delta = c.numerics().density_diffusion();
  k.numerics.xsph = c.numerics().xsph();
  for (const auto& j : c.jet()) {
    JetColumn col;
    col.tip = vec(j.tip());
    col.direction = vec(j.direction()).normalized();
    col.diameter = j.diameter();
    col.length = j.length();
    col.speed = j.speed();
    col.spacing = j.spacing();
    k.jets.push_back(col);
  }
  k.gravity = vec(c.gravity());
  return k;
}

}  // namespace awj::sph
