#pragma once
// A continuous jet inlet: emits lattice layers of particles at the rate that
// carries the requested water and abrasive mass flows.

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sph_solver/config.hpp"
#include "sph_solver/material_lottery.hpp"
#include "sph_solver/particles.hpp"

namespace awj::sph {

/// Emits layer k (k = 0, 1, ...) at t_k = k spacing / speed from the disc
/// centre(t_k) = centre + traverse t_k: the disc's square-lattice sites of
/// radius <= D/2, each given a material by a MaterialStream (the randomized
/// algorithm, material_lottery.hpp) whose count fraction is the abrasive
/// volume fraction phi_a = Q_a / (Q_a + Q_w), Q = mass flow / reference
/// density (Wang et al. 2010 sect. 3.3; equal lattice volumes, so count and
/// volume fractions agree). A particle moves with speed direction +
/// traverse, and is placed where it has travelled by the time it is created.
/// Masses make the mass flows exact on average: per layer period
/// T = spacing / speed the inlet emits N sites, N (1 - phi_a) water on
/// average, so
///   m_water    = water_mass_flow    T / (N (1 - phi_a)),
///   m_abrasive = abrasive_mass_flow T / (N phi_a),
/// and, since the stream keeps the cumulative abrasive count within 1/2 of
/// phi_a times the total, each emitted mass stays within one particle mass of
/// its flow times the time. Density starts at the material's reference
/// density. If the disc is wider than the diameter D_eq = sqrt(4 (Q_w + Q_a)
/// / (pi speed)) that carries the flows at full density, the particles carry
/// less mass than their lattice volume holds (a sparser jet); at D_eq they
/// match it (equivalent_diameter()).
/// With abrasive grains (Config::has_grains) every site is water, of mass
/// water_mass_flow T / N, and after layer k the inlet has emitted
/// round(abrasive_mass_flow (k + 1) T / m_g) grains of mass m_g = rho_a pi
/// d^3 / 6 in all: those due with layer k are drawn uniformly in the disc and
/// up to one spacing ahead of it (std::mt19937_64 with the inlet's seed,
/// uniform_unit), inside the water emitted before, moving with it.
class InletEmitter {
 public:
  InletEmitter(const JetInlet& inlet, const Config& config, std::uint64_t seed);

  /// Appends every layer due at or before time t that is not yet emitted;
  /// ids continue from next_id. Returns the number of particles added.
  std::size_t emit(double t, Particles& particles, std::int64_t& next_id);

  double layer_period() const { return period_; }
  std::size_t sites_per_layer() const { return section_.size(); }
  double abrasive_count_fraction() const { return phi_; }
  double water_particle_mass() const { return water_mass_; }
  double abrasive_particle_mass() const { return abrasive_mass_; }
  /// Diameter of a full-density column carrying the same mass flows.
  double equivalent_diameter() const { return equivalent_diameter_; }
  long long layers_emitted() const { return layers_; }
  std::uint64_t grains_emitted() const { return grains_; }
  /// The emission schedule and the random streams, for checkpoints (solver_state.hpp).
  template <class Visitor>
  void visit_state(Visitor& v);

 private:
  JetInlet inlet_;
  std::vector<std::pair<double, double>> section_;  // lattice offsets in the disc
  Eigen::Vector3d u_, w_;                           // disc basis
  double period_ = 0, phi_ = 0, water_mass_ = 0, abrasive_mass_ = 0, equivalent_diameter_ = 0;
  double rho_water_ = 0, rho_abrasive_ = 0, h_ = 0, radius_water_ = 0, radius_abrasive_ = 0;
  MaterialStream stream_;
  std::vector<std::uint8_t> layer_material_;
  long long layers_ = 0;
  // Abrasive grains instead of abrasive sites (0 grains per layer: none).
  double grains_per_layer_ = 0;
  FluidMaterial grain_;
  std::mt19937_64 grain_engine_;
  std::uint64_t grains_ = 0;
  void emit_grains(const Eigen::Vector3d& centre, const Eigen::Vector3d& velocity, Particles& q, std::int64_t& next_id);
};

}  // namespace awj::sph
