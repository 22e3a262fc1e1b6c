#pragma once
// Input description of one FEM run: material, mesh, boundary conditions and
// numerical controls. Plain data; Solver validates it.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "fem_solver/mesh.hpp"
#include "fem_solver/penetration.hpp"

namespace awj::fem {

// Optional elastic-plastic behaviour of the target: LS-DYNA *MAT_PLASTIC_KINEMATIC
// (MAT_003; LS-DYNA Theory Manual, material 3; Krieg & Key 1976): J2 plasticity,
// bilinear hardening, kinematic/isotropic mix beta, Cowper-Symonds rate scaling.
// Defaults: AISI 1018, Wang et al. 2010, Table 3: yield 260 MPa; tangent
// modulus from a bilinear fit through (yield strain, 260 MPa) and (failure
// strain 0.33, tensile strength 350 MPa): E_tan = (350 - 260) MPa / (0.33 -
// 260e6 / 210e9) = 90e6 / 0.32876 = 273.8 MPa.
// `enabled == false` (default) keeps the material purely elastic.
//
// Element erosion (LS-DYNA MAT_003 FS; *MAT_ADD_EROSION MXEPS for the
// principal strain): an element whose effective plastic strain reaches
// `failure_strain`, or whose largest principal logarithmic strain
// ln(lambda_max) (lambda_max the largest principal stretch of the deformation
// gradient F from the initial configuration) reaches
// `failure_principal_strain`, is deleted: it carries no force from then on.
// Default FS 0.33: AISI 1018 failure strain, Wang et al. 2010, Table 3.
// 0 switches a criterion off. Both act only while `enabled`.
struct PlasticKinematic {
  bool enabled = false;
  double yield_stress = 260e6;     // sigma_0 (Pa), > 0
  double tangent_modulus = 273.8e6;  // E_tan (Pa), 0 <= E_tan < young (0 = perfectly plastic)
  double beta = 0;                 // hardening mix: 0 kinematic, 1 isotropic, in [0, 1]
  double cs_c = 0, cs_p = 0;       // Cowper-Symonds C (1/s) and p: both 0 = off, both > 0 = on
  double failure_strain = 0.33;    // effective plastic strain at erosion, >= 0 (0 = never)
  double failure_principal_strain = 0;  // largest principal log strain at erosion, >= 0 (0 = off)
};

// Optional Johnson-Cook thermo-viscoplasticity with Johnson-Cook ductile
// damage (johnson_cook.hpp), the alternative to `plastic` (not both):
// flow stress (Johnson & Cook 1983, 7th Int. Symp. Ballistics, 541-547)
//   sigma_y = (A + B eps_p^n)(1 + C ln max(eps_dot_p / eps_dot_0, 1))(1 - T*^m),
// T* = (T - T_room) / (T_melt - T_room) in [0, 1], T from adiabatic heating
// dT = chi sigma_y d eps_p / (rho c_p); failure strain (Johnson & Cook 1985,
// Eng. Fract. Mech. 21:31-48)
//   eps_f = [D1 + D2 exp(D3 sigma*)][1 + D4 ln max(eps_dot_p / eps_dot_0, 1)][1 + D5 T*],
// sigma* = mean stress / von Mises stress; damage D = sum d eps_p / eps_f,
// and the element erodes (erosion.hpp) when D reaches 1. With
// regularisation_length L_ref > 0, eps_f is scaled by (L_ref / L_e)^k for an
// element of size L_e = V0^(1/3) (crack-band argument, johnson_cook.hpp).
//
// Defaults: no Johnson-Cook set for AISI 1018 was found, so they are those of
// Armco iron, the low-carbon iron of the original papers: flow A, B, n, C, m
// and T_melt from Johnson & Cook 1983 (Armco iron); D1..D5 from Johnson &
// Cook 1985 (Armco iron); c_p = 447 J/(kg K), Armco iron at 300 K (Incropera
// & DeWitt, Fundamentals of Heat and Mass Transfer, Table A.1); chi = 0.9
// (Taylor & Quinney 1934, Proc. R. Soc. A 143:307); eps_dot_0 = 1 1/s, the
// reference rate of both papers; T_room = 293 K (20 C).
// `enabled == false` (default) leaves it off.
struct JohnsonCook {
  bool enabled = false;
  double a = 175e6;                    // A (Pa), > 0
  double b = 380e6;                    // B (Pa), >= 0
  double n = 0.32;                     // hardening exponent, > 0
  double c = 0.060;                    // rate coefficient C, >= 0
  double m = 0.55;                     // thermal softening exponent, > 0
  double reference_strain_rate = 1.0;  // eps_dot_0 (1/s), > 0
  double room_temperature = 293.0;     // T_room (K), > 0; also the initial temperature
  double melt_temperature = 1811.0;    // T_melt (K), > T_room
  double specific_heat = 447.0;        // c_p (J/(kg K)), > 0
  double taylor_quinney = 0.9;         // chi, in [0, 1]; 0 keeps T = T_room
  double d1 = -2.20, d2 = 5.43, d3 = -0.47, d4 = 0.016, d5 = 0.63;  // D1..D5, finite
  double regularisation_length = 0;    // L_ref (m), >= 0; 0 = no size scaling
  double regularisation_exponent = 1;  // k, in [0, 2]; 1 = crack band
};

// Isotropic linear elastic steel. Defaults: AISI 1018, Wang et al. 2010, Table 3.
struct ElasticMaterial {
  double density = 7860;   // kg/m^3
  double young = 210e9;    // Pa
  double poisson = 0.284;  // -
  PlasticKinematic plastic;  // off by default
  JohnsonCook johnson_cook;  // off by default; not together with plastic
};

// One axis of a structured box mesh. If `refined`, the cell size grows
// linearly with distance from `focus` so that largest/smallest == size_ratio;
// sizes are normalised so the cells span [min, max] exactly.
struct AxisSpec {
  double min = 0, max = 1;
  int cells = 1;
  bool refined = false;
  double focus = 0;
  double size_ratio = 1;
};

struct BoxMeshSpec {
  AxisSpec x, y, z;
};

// Axis-aligned box, used to select nodes.
struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p, double tol) const {
    return (p.array() >= lo.array() - tol).all() && (p.array() <= hi.array() + tol).all();
  }
};

// Velocity components held at zero for the nodes inside `region` or, when
// `nodes` is not empty, for those nodes (indices into the mesh, e.g. of a
// Gmsh physical surface, gmsh_reader.hpp).
struct FixedNodes {
  Box region;
  std::vector<int> nodes;
  bool x = false, y = false, z = false;
};

// Exterior faces whose four nodes all lie inside `region` (initial
// coordinates), e.g. for non-reflecting boundaries.
struct FaceSet {
  Box region;
};

// The nodes inside `region` (initial coordinates) start with `velocity`
// instead of Config::initial_velocity (e.g. the struck top layer of a block).
struct VelocityRegion {
  Box region;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

// Rigid frictionless plane. `normal` points toward the body side; nodes may
// not cross to the other side.
struct RigidWall {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

struct Config {
  ElasticMaterial material;
  BoxMeshSpec mesh;
  // A hexahedral mesh given instead (Gmsh file, cylinder_mesher.hpp): when
  // set, Solver(config) uses it and not `mesh`.
  std::shared_ptr<const Mesh> hex_mesh;
  std::vector<FixedNodes> fixed;
  std::vector<RigidWall> walls;
  // Lysmer-Kuhlemeyer viscous (non-reflecting) boundary on these faces of the
  // initial exterior (see boundary.hpp, nonreflecting_traction).
  std::vector<FaceSet> non_reflecting;
  Eigen::Vector3d initial_velocity = Eigen::Vector3d::Zero();
  std::vector<VelocityRegion> initial_velocity_regions;  // applied in order after initial_velocity
  double hourglass_coefficient = 0.1;  // Q_hg of LS-DYNA hourglass type 1
  // The fully integrated brick (selective_reduced_hex.hpp) instead of the
  // one-point brick with hourglass control: off; on, for the elements whose
  // initial centre lies in one of full_integration_regions, or for every
  // element when there is none.
  bool full_integration = false;
  std::vector<Box> full_integration_regions;
  double time_step_scale = 0.9;        // fraction of the element critical step
  // Mixed time integration (time_levels.hpp): each element updated at its
  // own stable step rounded down to 2^k fine steps, k <= max_time_level
  // (at most kMaxTimeLevel); 0: every element at every step (single rate).
  // Not with walls.
  int max_time_level = 0;
  // Where the output measures the depth of penetration (penetration.hpp);
  // none: no depth output. The solver itself does not use it.
  std::optional<PenetrationProbe> penetration;
};

}  // namespace awj::fem
