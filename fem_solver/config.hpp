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

// Isotropic linear elastic steel. Defaults: AISI 1018, Wang et al. 2010, Table 3.
struct ElasticMaterial {
  double density = 7860;   // kg/m^3
  double young = 210e9;    // Pa
  double poisson = 0.284;  // -
  PlasticKinematic plastic;  // off by default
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
  double time_step_scale = 0.9;        // fraction of the element critical step
  // Where the output measures the depth of penetration (penetration.hpp);
  // none: no depth output. The solver itself does not use it.
  std::optional<PenetrationProbe> penetration;
};

}  // namespace awj::fem
