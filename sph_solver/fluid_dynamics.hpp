#pragma once
// Weakly compressible SPH rates: density, velocity and internal energy.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sph_solver/config.hpp"
#include "sph_solver/material_eos.hpp"
#include "sph_solver/neighbour_grid.hpp"
#include "sph_solver/particles.hpp"
#include "sph_solver/surface_planes.hpp"
#include "sph_solver/wall_boundary.hpp"

namespace awj::sph {

/// The largest and smallest h of `count` particles (the pair loops' reach).
double largest_smoothing_length(const double* h, std::ptrdiff_t count);
double smallest_smoothing_length(const double* h, std::ptrdiff_t count);

/// Sets p and c of every particle from its rho and e, with the EOS of its
/// material (eos[material]).
void update_pressure_and_sound_speed(Particles& particles, const std::vector<MaterialEos>& eos);

/// The velocity the pair terms of FluidDynamics::compute_rates take for each
/// particle: v + dt (a + gravity + f_ext / m), with the a and f_ext the
/// particles hold on entry; dt = 0 (the default) gives v itself. Solver::step
/// passes dt/2 there, for the velocity at the end of the step.
struct VelocityPrediction {
  double dt = 0.0;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
};

/// SPH rate equations (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543;
/// cited by section), with grad W_ij = grad_i W(x_i - x_j, h_ij),
/// h_ij = (h_i + h_j)/2, v_ij = v_i - v_j, r_ij = x_i - x_j:
///   continuity:             drho_i/dt = rho_i sum_j (m_j/rho_j) v_ij . grad W_ij
///                           (Monaghan 2005, Rep. Prog. Phys. 68:1703, sect. 4: the
///                           form for unequal densities, and rho stays positive)
///   momentum   (sect. 3):   dv_i/dt  = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad W_ij
///   energy     (sect. 3, with the viscous term of sect. 4):
///                           de_i/dt  = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) v_ij . grad W_ij
///   artificial viscosity (sect. 4, eq. 4.1):
///     Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  if v_ij . r_ij < 0, else 0,
///     mu_ij = h_ij v_ij . r_ij / (r_ij^2 + eta^2 h_ij^2),  c_ij, rho_ij arithmetic means.
/// Optional numerics (config.hpp, Numerics):
///   kernel: W is the cubic spline or the Wendland C2 kernel (kernel.hpp); the
///     choice is a template parameter of the pair loop, so W stays inlined.
///   delta > 0: delta-SPH density diffusion (Molteni & Colagrossi 2009, Comput.
///     Phys. Commun. 180:861, eq. 5) added to the continuity equation,
///       drho_i/dt += delta h_ij c0 sum_j 2 (rho_i - rho_j) (r_ij . grad W_ij)
///                    / (r_ij^2 + eta^2 h_ij^2) V_j,   V_j = m_j / rho_j,
///     written with r_ij = x_i - x_j (their psi_ij uses x_j - x_i, hence the
///     order rho_i - rho_j). Since r_ij . grad W_ij <= 0, a density peak
///     decreases; the term is exactly zero for uniform density, and the
///     pairwise V_i V_j (...) is antisymmetric, so sum_i V_i drho_i/dt of the
///     term vanishes. c0 = the EOS reference sound speed of the pair's
///     material; the term acts between particles of the same material only
///     (diffusing density across the water-abrasive interface, where the
///     rest densities differ fourfold, would be unphysical).
///   xsph > 0: XSPH (Monaghan 1989, J. Comput. Phys. 82:1) drift velocity
///     correction dv_i = xsph sum_j m_j (v_j - v_i) / rho_ij W_ij, used in the
///     drift only (compute_xsph_correction), never in the momentum.
/// Walls (wall_boundary.hpp; Adami, Hu & Adams 2012, J. Comput. Phys.
/// 231:7057): dummy particle w with volume V_w, pressure p_w extrapolated by
/// compute_wall_pressure and density rho_w enters the sums above as a particle
/// of mass m_w = rho_w V_w and velocity zero; free-slip walls take no part in
/// the artificial viscosity, no-slip walls do (with v_w = 0). Delta-SPH does
/// not act across walls.
/// The acceleration is the internal one only (gravity and external forces are
/// added by the integrator). Every pairwise factor is built from symmetric
/// expressions so that the (j,i) term is bitwise the negative of the (i,j)
/// term; each particle gathers its own sum (no scatter, no atomics), and total
/// momentum is still conserved to round-off.
/// Energy (Monaghan 1992 sect. 3): with F_ij = p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij
/// symmetric and grad W_ij antisymmetric,
///   sum_i m_i v_i . dv_i/dt = -1/2 sum_ij m_i m_j F_ij v_ij . grad W_ij = -sum_i m_i de_i/dt,
/// so the fluid pairs conserve kinetic + internal energy exactly, whatever the
/// x, v, rho, e and h the rates take (XSPH, delta-SPH and variable h
/// included); only the time integration (Solver) can break that. Wall pairs
/// do not conserve it (wall_power).
class FluidDynamics {
 public:
  /// reference_sound_speed[m] is c0 of the delta-SPH term for material m
  /// (unused if delta = 0).
  /// hugoniot_slope[m]: the Us-up slope of material m for the Riemann SPH's
  /// two-shock impedance (0: acoustic; unused without the Riemann SPH).
  explicit FluidDynamics(const Numerics& numerics, std::vector<double> reference_sound_speed = {0.0},
                         std::vector<double> hugoniot_slope = {})
      : numerics_(numerics), c0_(std::move(reference_sound_speed)), slope_(std::move(hugoniot_slope)) {}

  /// Fills ax, ay, az, drho_dt, de_dt from x, v, rho, p, c, mass, h; the grid
  /// must have been built from the same positions with cell size >= 2 max h.
  /// With walls (and their grid, cell size >= 2 max h of fluid and walls),
  /// their particles take part and wall_force() holds, per wall, the force
  /// the wall exerts on the fluid.
  /// The pair terms take the velocities of `prediction`.
  void compute_rates(Particles& particles, const NeighbourGrid& grid, const WallParticles* walls = nullptr,
                     const NeighbourGrid* wall_grid = nullptr, std::size_t wall_count = 0,
                     const VelocityPrediction& prediction = {});

  /// Adami et al. 2012 eq. (27) for static walls:
  ///   p_w = [sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf] / sum_f W_wf,
  /// over the fluid particles f within the support (h_wf = (h_w + h_f)/2);
  /// rho_w = eos.density_for_pressure(p_w). A wall particle with no fluid
  /// neighbour gets p_w = 0.
  void compute_wall_pressure(WallParticles& walls, const Particles& particles, const NeighbourGrid& grid,
                             const Eigen::Vector3d& gravity, const MaterialEos& eos) const;

  /// 3 values (x, y, z) per wall [N], from the last compute_rates.
  const std::vector<double>& wall_force() const { return wall_force_; }
  /// Per wall [W], from the last compute_rates: the rate at which its pair
  /// terms change the fluid's kinetic plus internal energy,
  ///   sum_i m_i sum_w (v_i . a_iw + de_iw/dt)
  ///     = -1/2 sum_i m_i sum_w m_w (p_i/rho_i^2 + p_w/rho_w^2 + Pi_iw) v_i . grad W_iw.
  /// A fluid-fluid pair gives each partner half of its work (the energy
  /// equation above), so that it changes nothing in the sum; a dummy particle
  /// does not move, takes the force but not its half of the work, and the sum
  /// is not zero. It is the work of the wall on the fluid that the boundary
  /// scheme makes up, booked by Solver::wall_work.
  const std::vector<double>& wall_power() const { return wall_power_; }

  /// Per particle, from the last compute_rates: 1 where it skipped the pair
  /// loops (numerics.ballistic_skip, ballistic_skip.cpp), and how many did;
  /// empty and 0 when the skip is off.
  const std::vector<unsigned char>& ballistic() const { return ballistic_; }
  std::size_t ballistic_count() const { return ballistic_count_; }

  /// max_j |mu_ij| per particle from the last compute_rates (time step).
  const std::vector<double>& max_abs_mu() const { return max_abs_mu_; }

  /// The terms of the coupled surface's mirror (surface_mirror.cpp) for
  /// every particle i with a plane e = surface_plane[i] >= 0, into
  /// planes.ax ... power[e]; they are not added to the particles' rates.
  /// Must follow compute_rates with the same particles and grid (it takes
  /// the velocities and fields that call gathered); raises max_abs_mu.
  void compute_surface_mirror(const Particles& particles, const NeighbourGrid& grid, SurfacePlanes& planes);

  /// Makes the particles of `material` grains of `diameter` [m]: outside the
  /// fluid's sums (compute_rates gives them zero rates and leaves them out of
  /// every fluid particle's sums), coupled to the water by
  /// compute_grain_forces instead.
  void set_grains(std::uint8_t material, double diameter) {
    grain_material_ = material;
    grain_diameter_ = diameter;
  }

  /// The grains' coupling to the water (grain_forces.cpp): sets each grain's
  /// acceleration and adds the reaction and the heat of the drag to the
  /// water around it. Must follow compute_rates with the same particles and
  /// grid (it takes the velocities that call gathered). Nothing without grains.
  void compute_grain_forces(Particles& particles, const NeighbourGrid& grid);

  /// Fills xsph_dv{x,y,z}() with the XSPH velocity correction from x, v, rho,
  /// mass, h (zero when numerics.xsph = 0); same grid requirement as above.
  void compute_xsph_correction(const Particles& particles, const NeighbourGrid& grid);
  const std::vector<double>& xsph_dvx() const { return xsph_dvx_; }
  const std::vector<double>& xsph_dvy() const { return xsph_dvy_; }
  const std::vector<double>& xsph_dvz() const { return xsph_dvz_; }

  /// Fills shift_{x,y,z}() with the particle shift of a step dt
  /// (particle_shifting.cpp; zero when numerics.shifting = 0), from the
  /// particle concentration that the last compute_rates summed (over the
  /// water and the walls' dummy particles at the positions of that call),
  /// the particles' velocity and h now, and the coupled surface's planes.
  void compute_particle_shift(const Particles& particles, const SurfacePlanes& planes, double dt);
  const std::vector<double>& shift_x() const { return shift_x_; }
  const std::vector<double>& shift_y() const { return shift_y_; }
  const std::vector<double>& shift_z() const { return shift_z_; }
  /// The concentration C below which a particle is on the free surface and
  /// not shifted, and below which its shift loses the component along
  /// grad C (which, that being the shift's direction, leaves none); the
  /// largest shift of one step, of h (particle_shifting.cpp).
  static constexpr double kShiftFreeSurface = 0.8, kShiftInterior = 0.95, kMaxShiftPerStep = 0.05;

  /// What the last rate evaluation left for the passes and the step that
  /// follow it, for checkpoints (solver_state.hpp).
  template <class Visitor>
  void visit_state(Visitor& v);

 private:
  template <class KernelT>
  void compute_rates_with(Particles& particles, const NeighbourGrid& grid, const WallParticles* walls,
                          const NeighbourGrid* wall_grid, std::size_t wall_count,
                          const VelocityPrediction& prediction);
  template <class KernelT>
  void compute_wall_pressure_with(WallParticles& walls, const Particles& particles, const NeighbourGrid& grid,
                                  const Eigen::Vector3d& gravity, const MaterialEos& eos) const;
  template <class KernelT>
  void compute_xsph_with(const Particles& particles, const NeighbourGrid& grid);
  template <class KernelT>
  void compute_grain_forces_with(Particles& particles, const NeighbourGrid& grid);
  // Fills ballistic_ from the gathered slot fields (ballistic_skip.cpp).
  void mark_ballistic(const NeighbourGrid& grid, const NeighbourGrid* wall_grid, double reach, double wall_reach);
  bool skips(std::size_t i) const { return i < ballistic_.size() && ballistic_[i]; }
  template <class KernelT>
  void compute_surface_mirror_with(const Particles& particles, const NeighbourGrid& grid, SurfacePlanes& planes);

  Numerics numerics_;
  std::vector<double> c0_;
  std::vector<double> slope_;  // per material
  std::vector<double> xsph_dvx_, xsph_dvy_, xsph_dvz_;
  std::vector<double> shift_x_, shift_y_, shift_z_;
  // C_i and grad C_i of the last compute_rates, by particle (empty without shifting).
  std::vector<double> concentration_, concentration_gx_, concentration_gy_, concentration_gz_;
  std::vector<double> max_abs_mu_;
  std::vector<unsigned char> ballistic_;
  std::size_t ballistic_count_ = 0;
  std::vector<std::uint32_t> run_rep_, run_end_;  // the slots' runs (ballistic_skip.cpp)
  std::vector<double> wall_force_;     // 3 per wall
  std::vector<double> wall_power_;     // 1 per wall
  // Per thread and wall: force x, y, z and power, summed into wall_force_ and wall_power_.
  static constexpr std::size_t kWallSums = 4;
  std::vector<double> thread_sums_;
  // The fields the pair loops read, gathered once per evaluation into the
  // slot (cell) order of the grids, so that a particle's neighbours are
  // contiguous in memory (fluid_dynamics.cpp). Reused: no allocation per step.
  struct FluidSlots {
    std::vector<double> vx, vy, vz, rho, c, h, mass, p, p_over_rho2, volume;  // p / rho^2, m / rho
    std::vector<double> slope;  // the material's Hugoniot slope
    std::vector<double> material;  // the material index, as the pair loop gathers it
  };
  struct WallSlots {
    std::vector<double> h, mass, p_over_rho2, rho, volume;  // mass = rho_w V_w
    std::vector<std::uint16_t> wall;
    std::vector<std::uint8_t> no_slip;
  };
  mutable FluidSlots fluid_slots_;  // also filled by the const compute_wall_pressure
  WallSlots wall_slots_;
  double h_max_ = 0.0;  // the largest h of the last compute_rates, for the passes that follow it
  int grain_material_ = -1;  // none
  double grain_diameter_ = 0.0;
  // Per grain of the last compute_grain_forces: its slot, the force on it,
  // the water velocity there and the Shepard sum of its neighbours.
  struct GrainSums {
    std::vector<std::uint32_t> slot;
    std::vector<double> fx, fy, fz, ux, uy, uz, shepard;
  };
  GrainSums grain_sums_;
};

}  // namespace awj::sph
