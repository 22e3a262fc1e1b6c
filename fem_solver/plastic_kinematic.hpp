#pragma once
// LS-DYNA *MAT_PLASTIC_KINEMATIC (MAT_003): J2 plasticity with bilinear
// combined kinematic/isotropic hardening and optional Cowper-Symonds rate
// scaling, integrated by radial return (Krieg & Key 1976; LS-DYNA Theory
// Manual, material model 3). Applied after the elastic Jaumann update: the
// elastic trial stress is returned to the yield surface.

#include <string>

#include "fem_solver/config.hpp"
#include "fem_solver/elastic_material.hpp"

namespace awj::fem {

// Throws std::invalid_argument naming `field`.name and the value. Checked
// whether or not `enabled` (a disabled block must still be sane).
void validate(const PlasticKinematic& plastic, double young, const std::string& field);

// Hardening modulus E_p = E_tan E / (E - E_tan).
double plastic_hardening_modulus(const PlasticKinematic& plastic, double young);

// Per-element history: back stress alpha (deviatoric, xx yy zz xy yz zx) and
// effective plastic strain.
struct PlasticHistory {
  double alpha[6] = {0, 0, 0, 0, 0, 0};
  double plastic_strain = 0;
};

// Radial return of the elastic trial stress `stress` (already advanced by
// jaumann_update over dt with velocity gradient L). The back stress is
// rotated with the same Jaumann spin first. `shear_modulus` G and
// `hardening_modulus` E_p as above. The yield stress is
// sigma_y = (sigma_0 + beta E_p eps_p) (1 + (eps_dot / C)^(1/p)) with the
// effective strain rate eps_dot = sqrt(2/3 D':D') when C, p > 0.
// Returns the plastic work per unit volume of the step, sigma_new : d eps^p.
double plastic_kinematic_return(const PlasticKinematic& plastic, double shear_modulus,
                                double hardening_modulus, const double velocity_gradient[3][3],
                                double dt, Stress& stress, PlasticHistory& history);

}  // namespace awj::fem
