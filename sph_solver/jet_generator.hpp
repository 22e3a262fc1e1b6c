#pragma once
// Initial particles of water-jet columns.

#include "sph_solver/config.hpp"
#include "sph_solver/particles.hpp"

namespace awj::sph {

/// Appends one jet column to `particles`: a cubic lattice of edge `spacing`
/// clipped to the cylinder of radius D/2 that extends from the tip backwards
/// over `length` along -direction. Layers sit at (k + 1/2) spacing behind the
/// tip, k = 0..round(length/spacing)-1; in a layer the lattice points (i, j)
/// spacing with radius <= D/2 are kept. Every particle moves with
/// speed * direction, has rho = rho0, e = 0, h = h_over_spacing * spacing,
/// radius = spacing/2. All particles get the same mass
///   m = rho0 pi (D/2)^2 length / N,
/// so the column's line density is exactly the nominal rho0 A whatever the
/// lattice count N. Ids continue from the current particle count.
/// Throws std::invalid_argument for a bad column (see validate_jet_column).
void append_jet_column(const JetColumn& jet, double rho0, double h_over_spacing, Particles& particles);

/// All jets of the configuration, ids 0..N-1 in jet order.
Particles generate_jet_particles(const Config& config);

}  // namespace awj::sph
