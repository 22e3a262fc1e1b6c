#include "fem_solver/plastic_kinematic.hpp"

#include <cmath>
#include <stdexcept>

namespace awj::fem {

void validate(const PlasticKinematic& p, double young, const std::string& field) {
  auto reject = [&](const std::string& name, const std::string& what, double value) {
    throw std::invalid_argument(field + "." + name + " " + what + " (got " + std::to_string(value) +
                                ")");
  };
  if (!(p.yield_stress > 0) || !std::isfinite(p.yield_stress))
    reject("yield_stress", "must be > 0", p.yield_stress);
  if (!(p.tangent_modulus >= 0 && p.tangent_modulus < young))
    reject("tangent_modulus", "must lie in [0, young)", p.tangent_modulus);
  if (!(p.beta >= 0 && p.beta <= 1)) reject("beta", "must lie in [0, 1]", p.beta);
  if (!(p.cs_c >= 0) || !std::isfinite(p.cs_c)) reject("cs_c", "must be >= 0", p.cs_c);
  if (!(p.cs_p >= 0) || !std::isfinite(p.cs_p)) reject("cs_p", "must be >= 0", p.cs_p);
  if ((p.cs_c > 0) != (p.cs_p > 0)) {
    if (p.cs_c > 0) reject("cs_p", "must be > 0 when cs_c > 0 (set both or neither)", p.cs_p);
    reject("cs_c", "must be > 0 when cs_p > 0 (set both or neither)", p.cs_c);
  }
}

double plastic_hardening_modulus(const PlasticKinematic& p, double young) {
  // LS-DYNA Theory Manual, material 3: E_p = E_tan E / (E - E_tan).
  return p.tangent_modulus * young / (young - p.tangent_modulus);
}

double plastic_kinematic_return(const PlasticKinematic& p, double G, double Ep, const double L[3][3],
                                double dt, Stress& s, PlasticHistory& h) {
  double* a = h.alpha;
  // Jaumann rotation of the back stress, alpha += dt (W alpha - alpha W),
  // with the same spin as jaumann_update (xx yy zz xy yz zx order).
  const double wxy = 0.5 * (L[0][1] - L[1][0]);
  const double wyz = 0.5 * (L[1][2] - L[2][1]);
  const double wzx = 0.5 * (L[2][0] - L[0][2]);
  if (wxy != 0 || wyz != 0 || wzx != 0) {
    const double w[3][3] = {{0, wxy, -wzx}, {-wxy, 0, wyz}, {wzx, -wyz, 0}};
    const double m[3][3] = {{a[0], a[3], a[5]}, {a[3], a[1], a[4]}, {a[5], a[4], a[2]}};
    double r[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double sum = 0;
        for (int k = 0; k < 3; ++k) sum += w[i][k] * m[k][j] - m[i][k] * w[k][j];
        r[i][j] = sum;
      }
    a[0] += dt * r[0][0];
    a[1] += dt * r[1][1];
    a[2] += dt * r[2][2];
    a[3] += dt * r[0][1];
    a[4] += dt * r[1][2];
    a[5] += dt * r[2][0];
  }

  // Relative deviatoric trial stress xi = s - alpha.
  const double mean = (s.xx + s.yy + s.zz) / 3.0;
  double xi[6] = {s.xx - mean - a[0], s.yy - mean - a[1], s.zz - mean - a[2],
                  s.xy - a[3],        s.yz - a[4],        s.zx - a[5]};
  const double xi_norm2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2] +
                          2.0 * (xi[3] * xi[3] + xi[4] * xi[4] + xi[5] * xi[5]);
  const double effective = std::sqrt(1.5 * xi_norm2);  // sqrt(3/2 xi : xi)

  double yield = p.yield_stress + p.beta * Ep * h.plastic_strain;
  if (p.cs_c > 0 && p.cs_p > 0) {
    // Cowper-Symonds: scale by 1 + (eps_dot / C)^(1/p), eps_dot = sqrt(2/3 D':D').
    const double dxx = L[0][0], dyy = L[1][1], dzz = L[2][2];
    const double dm = (dxx + dyy + dzz) / 3.0;
    const double dxy = 0.5 * (L[0][1] + L[1][0]);
    const double dyz = 0.5 * (L[1][2] + L[2][1]);
    const double dzx = 0.5 * (L[2][0] + L[0][2]);
    const double dd = (dxx - dm) * (dxx - dm) + (dyy - dm) * (dyy - dm) + (dzz - dm) * (dzz - dm) +
                      2.0 * (dxy * dxy + dyz * dyz + dzx * dzx);
    const double rate = std::sqrt(2.0 / 3.0 * dd);
    yield *= 1.0 + std::pow(rate / p.cs_c, 1.0 / p.cs_p);
  }
  const double f = effective - yield;
  if (!(f > 0)) return 0.0;

  // Radial return (exact for linear hardening under proportional loading):
  // d eps_p = f / (3 G + E_p); flow direction n = (3/2) xi / |xi|_eff;
  // s_new = s_trial - 2 G d eps_p n; alpha += (1 - beta) (2/3) E_p d eps_p n.
  const double deps = f / (3.0 * G + Ep);
  const double k_stress = 3.0 * G * deps / effective;                  // 2 G (3/2) deps / eff
  const double k_alpha = (1.0 - p.beta) * Ep * deps / effective;       // (2/3) E_p (3/2) deps / eff
  double* sv[6] = {&s.xx, &s.yy, &s.zz, &s.xy, &s.yz, &s.zx};
  double work = 0;
  for (int c = 0; c < 6; ++c) {
    *sv[c] -= k_stress * xi[c];
    a[c] += k_alpha * xi[c];
  }
  // Plastic work sigma_new : d eps^p, d eps^p = (3/2) deps xi / eff (deviatoric).
  const double mean_new = (s.xx + s.yy + s.zz) / 3.0;
  const double snew[6] = {s.xx - mean_new, s.yy - mean_new, s.zz - mean_new, s.xy, s.yz, s.zx};
  for (int c = 0; c < 6; ++c) work += (c < 3 ? 1.0 : 2.0) * snew[c] * xi[c];
  work *= 1.5 * deps / effective;
  h.plastic_strain += deps;
  return work;
}

}  // namespace awj::fem
