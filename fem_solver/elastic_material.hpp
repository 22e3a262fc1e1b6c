#pragma once
// Isotropic linear hypoelasticity with the Jaumann objective stress rate.

#include <string>

#include "fem_solver/config.hpp"

namespace awj::fem {

struct LameConstants {
  double lambda = 0, mu = 0;
};

// Throws std::invalid_argument naming the field for non-physical input.
void validate(const ElasticMaterial& material, const std::string& field);

LameConstants lame_constants(const ElasticMaterial& material);

// Dilatational wave speed c_p = sqrt((lambda + 2 mu) / rho).
double p_wave_speed(const ElasticMaterial& material);

// Symmetric stress in Voigt-like order xx, yy, zz, xy, yz, zx.
struct Stress {
  double xx, yy, zz, xy, yz, zx;
};

// One step of sigma_new = sigma + dt (lambda tr(D) I + 2 mu D + W sigma - sigma W)
// for velocity gradient L[i][j] = dv_i/dx_j. Returns the stress power per
// unit volume sigma_mid : D with sigma_mid = (sigma_old + sigma_new) / 2.
double jaumann_update(const LameConstants& lame, const double velocity_gradient[3][3], double dt,
                      Stress& stress);

}  // namespace awj::fem
