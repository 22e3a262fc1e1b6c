#include "fem_solver/elastic_material.hpp"

#include <cmath>
#include <stdexcept>

namespace awj::fem {

void validate(const ElasticMaterial& m, const std::string& field) {
  auto reject = [&](const std::string& name, const std::string& what, double value) {
    throw std::invalid_argument(field + "." + name + " " + what + " (got " + std::to_string(value) +
                                ")");
  };
  if (!(m.density > 0) || !std::isfinite(m.density)) reject("density", "must be > 0", m.density);
  if (!(m.young > 0) || !std::isfinite(m.young)) reject("young", "must be > 0", m.young);
  if (!(m.poisson > -1.0 && m.poisson < 0.5)) reject("poisson", "must lie in (-1, 0.5)", m.poisson);
}

LameConstants lame_constants(const ElasticMaterial& m) {
  // Isotropic elasticity, e.g. Timoshenko & Goodier, Theory of Elasticity:
  // lambda = E nu / ((1 + nu)(1 - 2 nu)), mu = E / (2 (1 + nu)).
  LameConstants lame;
  lame.lambda = m.young * m.poisson / ((1.0 + m.poisson) * (1.0 - 2.0 * m.poisson));
  lame.mu = m.young / (2.0 * (1.0 + m.poisson));
  return lame;
}

double p_wave_speed(const ElasticMaterial& m) {
  // Dilatational (P) wave speed (Graff 1975, Wave Motion in Elastic Solids, Ch. 5):
  // c_p = sqrt((lambda + 2 mu) / rho).
  const LameConstants lame = lame_constants(m);
  return std::sqrt((lame.lambda + 2.0 * lame.mu) / m.density);
}

double jaumann_update(const LameConstants& lame, const double L[3][3], double dt, Stress& s) {
  // Rate of deformation D = sym(L) and spin W = skew(L).
  const double dxx = L[0][0], dyy = L[1][1], dzz = L[2][2];
  const double dxy = 0.5 * (L[0][1] + L[1][0]);
  const double dyz = 0.5 * (L[1][2] + L[2][1]);
  const double dzx = 0.5 * (L[2][0] + L[0][2]);
  const double wxy = 0.5 * (L[0][1] - L[1][0]);
  const double wyz = 0.5 * (L[1][2] - L[2][1]);
  const double wzx = 0.5 * (L[2][0] - L[0][2]);  // W_zx = -W_xz
  const double w[3][3] = {{0, wxy, -wzx}, {-wxy, 0, wyz}, {wzx, -wyz, 0}};
  const double sig[3][3] = {{s.xx, s.xy, s.zx}, {s.xy, s.yy, s.yz}, {s.zx, s.yz, s.zz}};
  // Rotation term R = W sigma - sigma W (Jaumann rate; Belytschko, Liu & Moran,
  // Nonlinear Finite Elements for Continua and Structures, 2000, Ch. 5, objective rates).
  double r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double sum = 0;
      for (int k = 0; k < 3; ++k) sum += w[i][k] * sig[k][j] - sig[i][k] * w[k][j];
      r[i][j] = sum;
    }
  const Stress old = s;
  // Hooke's law in rate form: sigma_dot^J = lambda tr(D) I + 2 mu D.
  const double lambda_trace = lame.lambda * (dxx + dyy + dzz);
  const double two_mu = 2.0 * lame.mu;
  s.xx += dt * (lambda_trace + two_mu * dxx + r[0][0]);
  s.yy += dt * (lambda_trace + two_mu * dyy + r[1][1]);
  s.zz += dt * (lambda_trace + two_mu * dzz + r[2][2]);
  s.xy += dt * (two_mu * dxy + r[0][1]);
  s.yz += dt * (two_mu * dyz + r[1][2]);
  s.zx += dt * (two_mu * dzx + r[2][0]);
  // Stress power per unit volume sigma : D at the mid-step stress.
  return 0.5 * ((old.xx + s.xx) * dxx + (old.yy + s.yy) * dyy + (old.zz + s.zz) * dzz) +
         ((old.xy + s.xy) * dxy + (old.yz + s.yz) * dyz + (old.zx + s.zx) * dzx);
}

}  // namespace awj::fem
