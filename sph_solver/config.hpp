#pragma once
// Input configuration of the SPH water-jet solver (plain data, validated by
// validate_config()).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace awj::sph {

/// Parameters of the Mie-Gruneisen equation of state (LS-DYNA *EOS_GRUNEISEN).
/// Defaults: water, Wang et al. 2010, Table 2.
struct MieGruneisenParams {
  double rho0 = 1000.0;   ///< reference density [kg/m^3]
  double c0 = 1480.0;     ///< bulk sound speed C, intercept of Us-up [m/s]
  double gamma0 = 0.4934; ///< Gruneisen coefficient
  double a = 1.397;       ///< first-order volume correction to gamma0
  double s1 = 2.56;       ///< Us-up slope coefficients
  double s2 = -1.986;
  double s3 = 0.2286;
};

struct FluidMaterial {
  std::string name = "water";
  MieGruneisenParams eos;
  /// p = max(p, pressure_cutoff); the default disables the cutoff.
  double pressure_cutoff = -1e300;
};

struct Numerics {
  /// Smoothing kernel; both have support 2h (kernel.hpp).
  enum class Kernel { CubicSpline, WendlandC2 };

  double h_over_spacing = 1.3; ///< smoothing length h = h_over_spacing * spacing
  double cfl = 0.2;            ///< Courant factor of the time step
  double alpha = 1.0;          ///< Monaghan artificial viscosity, linear term
  double beta = 2.0;           ///< Monaghan artificial viscosity, quadratic term
  double eta2 = 0.01;          ///< singularity guard eta^2 in mu_ij (and in the delta-SPH term)
  Kernel kernel = Kernel::CubicSpline;  ///< smoothing kernel
  /// delta-SPH density diffusion (Molteni & Colagrossi 2009), in [0, 1];
  /// 0 = off (default), typical 0.1.
  double delta = 0.0;
  /// XSPH drift correction epsilon (Monaghan 1989), in [0, 1]; 0 = off
  /// (default), typical 0.5. Affects positions only, never v or momentum.
  double xsph = 0.0;
};

/// A cylinder of water moving along its axis.
struct JetColumn {
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();       ///< centre of the leading face [m]
  Eigen::Vector3d direction = Eigen::Vector3d::Zero(); ///< unit flow direction
  double diameter = 0.0; ///< [m]
  double length = 0.0;   ///< [m], measured from the tip along -direction
  double speed = 0.0;    ///< [m/s], >= 0
  double spacing = 0.0;  ///< lattice spacing [m]
};

struct Config {
  FluidMaterial material;
  Numerics numerics;
  std::vector<JetColumn> jets;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero(); ///< [m/s^2]
};

/// Throws std::invalid_argument naming the first bad field and its value.
void validate_config(const Config& config);

/// Throws std::invalid_argument if one jet column is not usable; `field` is the
/// name prefix used in the message (e.g. "jets[2]").
void validate_jet_column(const JetColumn& jet, const std::string& field);

}  // namespace awj::sph
