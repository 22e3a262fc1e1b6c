#pragma once
// Input of the contact computation: the two sides of the interface and the
// penalty parameters, as structures of arrays (one contiguous vector per field).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace awj::coupler {

// Slave nodes: the SPH particles near the contact region.
struct ParticleInterface {
  std::vector<double> x, y, z;     // centre position (m)
  std::vector<double> vx, vy, vz;  // velocity (m/s)
  std::vector<double> mass;        // kg, > 0
  std::vector<double> radius;      // contact radius (m), >= 0
  // Optional, one per particle, unique: lets the contact follow a particle
  // from window to window (PenaltyContact's ignored penetration). Empty:
  // every window stands alone.
  std::vector<std::int64_t> id;
  // Optional, one per particle: nonzero for a rigid solid (an abrasive
  // grain), damped with ContactParameters::solid_damping_ratio. Empty: none.
  std::vector<std::uint8_t> solid;

  std::size_t size() const { return x.size(); }
};

// Master segments: the target's exterior quads. Node indices are local,
// 0..node_count()-1.
struct SurfaceInterface {
  std::vector<double> x, y, z;     // node position (m)
  std::vector<double> vx, vy, vz;  // node velocity (m/s)
  std::vector<double> mass;        // lumped node mass (kg), > 0
  // Counter-clockwise seen from outside, so the outward normal is
  // (x2-x0) x (x3-x1).
  std::vector<std::array<int, 4>> faces;
  // Changes whenever faces appear or vanish (erosion): the State's
  // face_revision (docs/protocol.md). Within one revision a face can come
  // under a particle only by the particle's or the face's motion.
  std::uint64_t face_revision = 0;

  std::size_t node_count() const { return x.size(); }
  std::size_t face_count() const { return faces.size(); }
};

struct ContactParameters {
  double penalty_scale = 0.1;  // s in k = s m*/dt^2 (LS-DYNA SOFT=1 style), > 0
  double damping_ratio = 0.0;  // fraction of critical, c = 2 zeta sqrt(k_t mu), >= 0 (the case's default: 1)
  double friction = 0.0;       // Coulomb coefficient, >= 0
  double solid_damping_ratio = 0.0;  // damping_ratio of solid particles (ParticleInterface::solid), >= 0
  // m* of a particle's stiffness s m*/dt^2: its own mass instead of the
  // smaller of its and its face nodes' (penalty_contact.cpp), for the
  // particles not marked solid and for the solid ones.
  bool fluid_particle_mass = false;
  bool solid_particle_mass = false;
  bool spread_reaction = false;      // spread a particle's reaction over the nodes within its radius (reaction_patch.hpp)
  // The reaction patch's radius over the contact radius, in [1, 2]: where
  // the contact radius was made smaller than the particle (the springs of
  // supported water start at half the radius sent), the reaction still
  // covers the particle. At most 2: the face hash holds the faces within
  // 2 r_max of a point (face_hash.hpp).
  double reaction_radius_scale = 1.0;
  // > 0: a fluid particle's (not solid) reaction is spread over this radius
  // (m) instead, the radius over which the surface support spreads its
  // planes' reactions (surface_support.hpp): the fluid's load is resolved at
  // the kernel's scale whether a plane or a spring holds the particle.
  double fluid_patch_radius = 0.0;
};

// Each throws std::invalid_argument naming the offending field and value.
void validate(const ParticleInterface& particles);
void validate(const SurfaceInterface& surface);
void validate(const ContactParameters& parameters);
void validate_window(double window);

}  // namespace awj::coupler
