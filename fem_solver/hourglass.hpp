#pragma once
// Flanagan-Belytschko viscous hourglass control for the one-point hexahedron.

#include "fem_solver/hex8.hpp"

namespace awj::fem {

// Hourglass base vectors Gamma_alpha at the corners: xi*eta, eta*zeta,
// zeta*xi, xi*eta*zeta.
inline constexpr int kHourglassBase[4][8] = {{1, -1, 1, -1, 1, -1, 1, -1},
                                             {1, 1, -1, -1, -1, -1, 1, 1},
                                             {1, -1, -1, 1, -1, 1, 1, -1},
                                             {-1, 1, -1, 1, 1, -1, 1, -1}};

// Viscous coefficient kappa = Q_hg rho c_p V^(2/3) / 4 (LS-DYNA type 1 scaling).
double hourglass_viscosity(double coefficient, double density, double wave_speed, double volume);

// Adds hourglass forces to `force` (corner-major: force[a][i]) and returns
// the hourglass dissipation power -sum f.v (>= 0).
double add_hourglass_forces(const HexVectors& corners, const HexVectors& velocity,
                            const HexGradient& dvdx, double volume, double kappa,
                            double force[8][3]);

}  // namespace awj::fem
