#include "fem_solver/hourglass.hpp"

#include <cassert>
#include <cmath>

namespace awj::fem {

double hourglass_viscosity(double coefficient, double density, double wave_speed, double volume) {
  // LS-DYNA Theory Manual, hourglass type 1 (viscous): kappa = Q_hg rho c V^(2/3) / 4.
  return 0.25 * coefficient * density * wave_speed * std::cbrt(volume * volume);
}

double add_hourglass_forces(const HexVectors& p, const HexVectors& v, const HexGradient& dvdx,
                            double volume, double kappa, double force[8][3]) {
  assert(volume > 0);
  const double inv_volume = 1.0 / volume;
  double power = 0.0;
  for (int alpha = 0; alpha < 4; ++alpha) {
    const int* base = kHourglassBase[alpha];
    // Flanagan & Belytschko 1981, IJNME 17:679, hourglass shape vectors:
    // gamma_a = Gamma_a - (Gamma . x_i) b_ia, orthogonal to every linear field.
    double h[3] = {0, 0, 0};
    for (int a = 0; a < 8; ++a) {
      h[0] += base[a] * p.x[a];
      h[1] += base[a] * p.y[a];
      h[2] += base[a] * p.z[a];
    }
    double gamma[8];
    for (int a = 0; a < 8; ++a)
      gamma[a] = base[a] - inv_volume * (h[0] * dvdx.bx[a] + h[1] * dvdx.by[a] + h[2] * dvdx.bz[a]);
    // Hourglass rates q_i = sum_a v_ia gamma_a; viscous force f_ia = -kappa q_i gamma_a.
    double q[3] = {0, 0, 0};
    for (int a = 0; a < 8; ++a) {
      q[0] += v.x[a] * gamma[a];
      q[1] += v.y[a] * gamma[a];
      q[2] += v.z[a] * gamma[a];
    }
    for (int a = 0; a < 8; ++a) {
      force[a][0] -= kappa * q[0] * gamma[a];
      force[a][1] -= kappa * q[1] * gamma[a];
      force[a][2] -= kappa * q[2] * gamma[a];
    }
    // Dissipated power -sum f.v = kappa |q|^2.
    power += kappa * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  }
  return power;
}

}  // namespace awj::fem
