#pragma once
// Weakly compressible SPH solver for water jets.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "sph_solver/config.hpp"
#include "sph_solver/fluid_dynamics.hpp"
#include "sph_solver/jet_inlet.hpp"
#include "sph_solver/material_eos.hpp"
#include "sph_solver/neighbour_grid.hpp"
#include "sph_solver/particles.hpp"
#include "sph_solver/wall_boundary.hpp"

namespace awj::sph {

/// 3-D weakly compressible SPH (rates: FluidDynamics, EOS: MieGruneisenEos)
/// integrated with kick-drift-kick velocity Verlet at variable dt
/// (Verlet 1967, Phys. Rev. 159:98; Monaghan 2005, Rep. Prog. Phys. 68:1703):
///   v^{n+1/2} = v^n + dt/2 a^n,   rho, e likewise with their rates,
///   x^{n+1}   = x^n + dt v^{n+1/2},
///   rates at (x^{n+1}, v*, rho^{n+1/2}, e^{n+1/2}),
///     v* = v^{n+1/2} + dt/2 (a^n + g + f_ext/m),
///   v^{n+1}   = v^{n+1/2} + dt/2 a^{n+1},   rho, e likewise,
/// with a = a_internal + g + f_ext/m. The internal part is stored apart from
/// f_ext, so a force the coupling writes between steps is used by the very
/// next half kick, and a constant f_ext adds exactly f_ext * dt of momentum.
/// Why v*, the predicted v^{n+1}, and not v^{n+1/2} (derived here): the energy
/// equation is the exact counterpart of the momentum equation at the velocity
/// the rates take, sum_i m_i (v_i . a_i + de_i/dt) = 0 (FluidDynamics), but a
/// kick of dt/2 changes the kinetic energy by dt/2 m a . (v_before + v_after)/2.
/// The two kicks that use the rates at n+1 have mean velocities v^{n+1} -+ dt/4 a;
/// taken at v^{n+1/2}, the rates lag them by dt/2 a and every step makes about
/// dt^2/2 sum_i m_i |a_i|^2 of energy out of nothing: positive, first order in
/// total (+4 % of the kinetic energy of a 1000 m/s impact at cfl 0.2). At v*
/// the two lags are -dt/4 a and +dt/4 a up to O(dt^2), they cancel, and the
/// error of a step is O(dt^3). Continuity and viscosity, which depend on v
/// too, take a velocity O(dt^2) off instead of O(dt). (The pressure the rates
/// take is still that of rho^{n+1/2}, e^{n+1/2}, half a step behind x^{n+1}:
/// that changes the forces but not this balance.) Momentum is conserved to
/// round-off.
/// Around the step: walls are fixed dummy particles (wall_boundary.hpp) whose
/// pressure is extrapolated before every rate evaluation; after the drift,
/// inlets emit the layers that are due (jet_inlet.hpp) and particles outside
/// the region of interest are removed; h follows Numerics::smoothing_length
/// in each half kick (Eq. 8 from the new rho, or Eq. 9 integrated with it).
/// What leaves or enters the system this way is tallied (Flux), so that
/// momentum and energy balances can still be closed; so is the work of the
/// coupling forces, of gravity and of the walls: their pair terms (Adami et
/// al. 2012) conserve momentum but not energy (FluidDynamics::wall_power).
class Solver {
 public:
  /// Validates the configuration (std::invalid_argument), generates the jet
  /// particles and computes the initial rates.
  explicit Solver(const Config& config);

  double time() const { return time_; }
  long long steps() const { return steps_; }

  /// Stable dt (time_step.hpp) from the current state and external forces.
  double stable_dt() const;
  /// Material of the particle that sets stable_dt() (-1 without particles).
  int limiting_material() const;

  /// One integration step; dt must be finite and > 0 (std::invalid_argument).
  void step(double dt);

  /// Steps of stable_dt() until t_end, the last one shortened so that
  /// time() == t_end exactly; external forces are held constant. Returns the
  /// number of steps (0 if t_end == time()). t_end < time() is rejected.
  int advance_to(double t_end);

  const Particles& particles() const { return particles_; }
  /// For the coupling (fx_ext...). If it changes x, v, rho or e, it must call
  /// recompute_rates() before the next step.
  Particles& particles_mutable() { return particles_; }
  void clear_external_forces();

  /// Re-evaluates p, c and the rates from the current state (with v itself
  /// unless a prediction is given: FluidDynamics::compute_rates).
  void recompute_rates(const VelocityPrediction& prediction = {});

  /// Particle rate evaluations so far (one per particle and evaluation),
  /// and those of them that skipped the pair loops (numerics.ballistic_skip).
  long long rate_evaluations() const { return rate_evaluations_; }
  long long ballistic_evaluations() const { return ballistic_evaluations_; }
  /// Per particle, 1 where the last evaluation skipped its pair loops.
  const std::vector<unsigned char>& ballistic() const { return dynamics_.ballistic(); }

  Eigen::Vector3d momentum() const;  ///< sum m v
  double kinetic_energy() const;     ///< sum m v^2 / 2
  double internal_energy() const;    ///< sum m e
  double max_pressure() const;       ///< 0 when there are no particles
  double mass() const;               ///< sum m

  /// Mass, momentum and energy that crossed the system's boundary.
  struct Flux {
    long long count = 0;
    double mass = 0.0, kinetic_energy = 0.0, internal_energy = 0.0;
    Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
    void add(const Particles& q, std::size_t i);  ///< tallies particle i
  };
  const Flux& emitted() const { return emitted_; }  ///< by inlets
  const Flux& removed() const { return removed_; }  ///< outside the region of interest

  const WallParticles& wall_particles() const { return walls_; }
  /// Force of wall k on the fluid at the last rate evaluation [N].
  Eigen::Vector3d wall_force(std::size_t k) const;
  /// Impulse of wall k on the fluid since the start [N s]: sum over half
  /// kicks of half_dt times the force, so it equals the momentum the wall gave.
  Eigen::Vector3d wall_impulse(std::size_t k) const { return wall_impulse_.at(k); }
  /// Energy the pair terms of wall k have given the fluid since the start
  /// [J] (FluidDynamics::wall_power: a rigid wall would give none, its
  /// dummy particles do): per half kick, half_dt times that power.
  double wall_work(std::size_t k) const { return wall_work_.at(k); }
  double wall_work() const;  ///< summed over the walls
  /// Work of the external (coupling) forces fx_ext... since the start [J]:
  /// per half kick, f . (v_before + v_after) / 2 half_dt, which is exactly the
  /// kinetic energy those forces add in that kick (the kick is linear in f).
  double external_work() const { return external_work_; }
  /// Work of gravity since the start [J], booked the same way.
  double gravity_work() const { return gravity_work_; }

  /// A tangent plane of the coupled surface for one particle (surface_planes.hpp).
  struct SurfacePlane {
    std::size_t particle;  ///< index into particles()
    Eigen::Vector3d point, normal, velocity;
  };
  /// Replaces the coupled surface's planes (none: an empty list). The rates
  /// are corrected at once: the old planes' terms out, the new ones' in
  /// (FluidDynamics::compute_surface_mirror), so the next half kick uses
  /// them; each plane's impulse starts from zero.
  void set_surface_planes(const std::vector<SurfacePlane>& planes);
  const SurfacePlanes& surface_planes() const { return planes_; }
  /// Work of the surface's mirror on the fluid since the start [J]: per
  /// half kick, half_dt times the planes' power. Coupling work, like
  /// external_work().
  double surface_work() const { return surface_work_; }
  const std::vector<InletEmitter>& inlets() const { return inlets_; }

  const Config& config() const { return config_; }
  const std::vector<MaterialEos>& eos() const { return eos_; }

  /// Every value the next step reads, for checkpoints: saved through a
  /// visitor, or restored into a Solver made from the same Config, after
  /// which the run goes on bit for bit (solver_state.hpp).
  template <class Visitor>
  void visit_state(Visitor& v);

 private:
  void half_kick(double half_dt);
  void update_smoothing_length(double half_dt);
  void drift(double dt);
  void emit_and_remove(double t);
  Eigen::Vector3d gravity_at(double t) const;  // inlets emit what is due by t; the region removes

  Config config_;
  std::vector<MaterialEos> eos_;
  FluidDynamics dynamics_;
  NeighbourGrid grid_;
  Particles particles_;
  WallParticles walls_;
  NeighbourGrid wall_grid_;
  std::vector<Eigen::Vector3d> wall_impulse_;
  std::vector<double> wall_work_;
  double external_work_ = 0.0, gravity_work_ = 0.0;
  SurfacePlanes planes_;
  double surface_work_ = 0.0;
  void add_surface_terms(double sign);  // sign * the planes' terms into the particles' rates
  std::vector<InletEmitter> inlets_;
  std::vector<std::uint8_t> keep_;
  std::int64_t next_id_ = 0;
  Flux emitted_, removed_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d::Zero();  // at time_ (Config::gravity_ramp_time)
  double time_ = 0.0;
  long long steps_ = 0;
  long long rate_evaluations_ = 0, ballistic_evaluations_ = 0;
};

}  // namespace awj::sph
