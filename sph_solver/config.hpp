#pragma once
// Input configuration of the SPH water-jet solver (plain data, validated by
// validate_config()).

#include <cstdint>
#include <limits>
#include <numbers>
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

/// Parameters of the abrasive's linear polynomial EOS, Wang et al. 2010 Eqs.
/// (11)-(16): p = C0^2 rho_mix mu, mu = rho / rho_mix - 1, with the moist
/// abrasive's reference density rho_mix = (1 - alpha0) rho_a + alpha0 rho_m
/// (Eq. 12), alpha0 = V_m / V the moisture volume fraction (Eq. 13).
/// Defaults: garnet, rho_a = 4100 kg/m^3 (#80 garnet as used in AWJ
/// studies), dry (alpha0 = 0), moisture = water, C0 = 9030 m/s (Wang et al.
/// 2010, after Eq. 16).
struct LinearPolynomialParams {
  double solid_density = 4100.0;   ///< rho_a [kg/m^3]
  double moisture_fraction = 0.0;  ///< alpha0 in [0, 1)
  double moisture_density = 1000.0;///< rho_m [kg/m^3]
  double c0 = 9030.0;              ///< C0 [m/s]
  /// Eq. (12).
  double rho_mix() const { return (1.0 - moisture_fraction) * solid_density + moisture_fraction * moisture_density; }
};

/// One particle material of the null-material model: pressure from an EOS,
/// no deviatoric stress (LS-DYNA *MAT_NULL, as in Wang et al. 2010 sect. 3.2).
struct FluidMaterial {
  enum class Eos { MieGruneisen, LinearPolynomial };
  std::string name = "water";
  Eos eos_kind = Eos::MieGruneisen;
  MieGruneisenParams eos;          ///< used when eos_kind == MieGruneisen
  LinearPolynomialParams linear;   ///< used when eos_kind == LinearPolynomial
  /// p = max(p, pressure_cutoff); the default disables the cutoff.
  double pressure_cutoff = -1e300;
  /// Contact diameter of one particle [m]; 0 = the lattice spacing it was made with.
  double particle_diameter = 0.0;
  /// > 0 (the abrasive only): its particles are discrete grains of this
  /// diameter [m] and of the solid's density, carried by the water's drag and
  /// pressure gradient (grain_forces.cpp) instead of SPH particles of the
  /// lattice; their contact diameter is the grain's. 0: SPH particles.
  double grain_diameter = 0.0;

  bool is_grain() const { return grain_diameter > 0.0; }
  /// One grain's volume pi d^3 / 6 [m^3] and mass [kg] (0 unless is_grain()).
  double grain_volume() const { return std::numbers::pi * grain_diameter * grain_diameter * grain_diameter / 6.0; }
  double grain_mass() const { return reference_density() * grain_volume(); }
  double reference_density() const { return eos_kind == Eos::MieGruneisen ? eos.rho0 : linear.rho_mix(); }
  double reference_sound_speed() const { return eos_kind == Eos::MieGruneisen ? eos.c0 : linear.c0; }
};

/// The abrasive (garnet) of Wang et al. 2010, sect. 3.2.2.
inline FluidMaterial abrasive_material() {
  FluidMaterial m;
  m.name = "abrasive";
  m.eos_kind = FluidMaterial::Eos::LinearPolynomial;
  return m;
}

/// Material codes of Particles::material: the index into Config::materials.
/// The water is always material 0; an abrasive, when present, material 1.
inline constexpr std::uint8_t kWater = 0;
inline constexpr std::uint8_t kAbrasive = 1;

struct Numerics {
  /// Smoothing kernel; both have support 2h (kernel.hpp).
  enum class Kernel { CubicSpline, WendlandC2 };

  double h_over_spacing = 1.3; ///< smoothing length h = h_over_spacing * spacing
  double cfl = 0.2;            ///< Courant factor of the time step
  double alpha = 1.0;          ///< Monaghan artificial viscosity, linear term
  double beta = 2.0;           ///< Monaghan artificial viscosity, quadratic term
  double eta2 = 0.01;          ///< singularity guard eta^2 in mu_ij (and in the delta-SPH term)
  Kernel kernel = Kernel::CubicSpline;  ///< smoothing kernel
  /// How the pairs dissipate: Monaghan's artificial viscosity Pi_ij (alpha,
  /// beta), or the Riemann SPH of Zhang, Hu & Adams 2017 (acoustic Riemann
  /// solver with their dissipation limiter; alpha and beta are then unused
  /// between fluid particles). fluid_pair_terms.cpp.
  enum class Scheme { ArtificialViscosity, Riemann };
  Scheme scheme = Scheme::ArtificialViscosity;
  /// delta-SPH density diffusion (Molteni & Colagrossi 2009), in [0, 1];
  /// 0 = off (default), typical 0.1.
  double delta = 0.0;
  /// XSPH drift correction epsilon (Monaghan 1989), in [0, 1]; 0 = off
  /// (default), typical 0.5. Affects positions only, never v or momentum.
  double xsph = 0.0;
  /// Fickian particle shifting coefficient A (Skillen et al. 2013, whose
  /// A = 2, Chrono::FSI's default), particle_shifting.cpp; 0 = off
  /// (default), at most 2 (the case checker). Positions only.
  double shifting = 0.0;
  /// Ballistic skip (ballistic_skip.cpp): a fluid particle whose whole
  /// support moves with it (velocity within ballistic_tolerance [m/s],
  /// density within rho ballistic_tolerance / c, pressure within
  /// rho c ballistic_tolerance of zero, no wall near) skips the pair loops
  /// and flies on its own velocity and forces (its particle shift is still
  /// computed); off by default. Tolerance 0 skips only where the pair terms
  /// are exactly zero.
  bool ballistic_skip = false;
  double ballistic_tolerance = 0.0;

  /// Smoothing-length evolution (Wang et al. 2010 sect. 2.2), with d = 3:
  ///   Fixed:   h = h0;
  ///   Density: h = h0 (rho_ref / rho)^(1/d)                      (Eq. 8);
  ///   Rate:    dh/dt = -(1/d) (h / rho) drho/dt, integrated        (Eq. 9);
  /// both bounded to [hmin h0, hmax h0] as LS-DYNA's *SECTION_SPH HMIN/HMAX
  /// (defaults 0.2 and 2.0 there).
  enum class SmoothingLength { Fixed, Density, Rate };
  SmoothingLength smoothing_length = SmoothingLength::Fixed;
  double hmin = 0.2;
  double hmax = 2.0;
};

/// A cylinder of particles moving along its axis: water, with a share of
/// abrasive particles placed by the randomized algorithm (material_lottery.hpp).
struct JetColumn {
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();       ///< centre of the leading face [m]
  Eigen::Vector3d direction = Eigen::Vector3d::Zero(); ///< unit flow direction
  double diameter = 0.0; ///< [m]
  double length = 0.0;   ///< [m], measured from the tip along -direction
  double speed = 0.0;    ///< [m/s], >= 0
  double spacing = 0.0;  ///< lattice spacing [m]
  double abrasive_volume_fraction = 0.0;  ///< in [0, 1); > 0 needs an abrasive material
  Eigen::Vector3d traverse_velocity = Eigen::Vector3d::Zero();  ///< added to every particle [m/s]
};

/// A box filled with a cubic lattice of one material at rest density
/// (validation scenes: dam break, hydrostatic column). Lattice points sit at
/// lo + (i + 1/2) spacing, inside [lo, hi].
struct FluidBlock {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  double spacing = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  std::uint8_t material = kWater;
};

/// A rigid planar wall: the parallelogram origin + s edge_u + t edge_v,
/// s, t in [0, 1], the fluid on the side of edge_u x edge_v. It is made of
/// fixed dummy particles in layers behind the plane (wall_boundary.hpp).
struct Wall {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d edge_u = Eigen::Vector3d::Zero(), edge_v = Eigen::Vector3d::Zero();
  double spacing = 0.0;   ///< dummy-particle spacing [m]
  bool no_slip = false;   ///< no-slip (viscous) or free-slip wall
};

/// A continuous inlet: a disc that emits lattice layers of particles along
/// `direction`, at the rate that carries the requested mass flows
/// (jet_inlet.hpp).
struct JetInlet {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();    ///< centre of the emitting disc [m]
  Eigen::Vector3d direction = Eigen::Vector3d::Zero(); ///< unit flow direction
  double diameter = 0.0;           ///< [m]
  double speed = 0.0;              ///< [m/s], > 0
  double spacing = 0.0;            ///< lattice spacing [m]
  double water_mass_flow = 0.0;    ///< [kg/s], > 0
  double abrasive_mass_flow = 0.0; ///< [kg/s], >= 0; > 0 needs an abrasive material
  Eigen::Vector3d traverse_velocity = Eigen::Vector3d::Zero();  ///< the nozzle's motion [m/s]
  double stop_time = std::numeric_limits<double>::infinity();   ///< no emission after [s]
};

/// Particles leaving this box are removed (and counted).
struct RegionOfInterest {
  bool enabled = false;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
};

struct Config {
  /// Index = material code; [0] is the water, [1] (optional) the abrasive.
  std::vector<FluidMaterial> materials{FluidMaterial{}};
  Numerics numerics;
  std::vector<JetColumn> jets;
  std::vector<FluidBlock> blocks;
  std::vector<Wall> walls;
  std::vector<JetInlet> inlets;
  RegionOfInterest region;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero(); ///< [m/s^2]
  /// Gravity grows smoothly from 0 to `gravity` over this time [s] (0 = at once).
  double gravity_ramp_time = 0.0;
  std::uint64_t seed = 1;  ///< of the randomized material assignment

  const FluidMaterial& water() const { return materials[kWater]; }
  bool has_abrasive() const { return materials.size() > kAbrasive; }
  /// The abrasive is discrete grains (FluidMaterial::grain_diameter).
  bool has_grains() const { return has_abrasive() && materials[kAbrasive].is_grain(); }
};

/// Throws std::invalid_argument naming the first bad field and its value.
void validate_config(const Config& config);

/// Throws std::invalid_argument if one jet column is not usable; `field` is the
/// name prefix used in the message (e.g. "jets[2]").
void validate_jet_column(const JetColumn& jet, const std::string& field);

}  // namespace awj::sph
