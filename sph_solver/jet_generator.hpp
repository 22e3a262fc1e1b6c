#pragma once
// Initial particles: jet columns (water with randomly placed abrasive) and
// fluid blocks.

#include <random>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sph_solver/config.hpp"
#include "sph_solver/particles.hpp"

namespace awj::sph {

/// Two unit vectors completing `axis` to an orthonormal basis; axis-aligned
/// axes get exact coordinate vectors.
void perpendicular_basis(const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& w);

/// Offsets (a, b) of the square lattice of edge `spacing` inside a disc of
/// `diameter` centred on a lattice point (radius <= D/2).
std::vector<std::pair<double, double>> disc_lattice(double diameter, double spacing);

/// centre + a point drawn uniformly in the disc of `radius` spanned by the
/// unit vectors u, w: radius R sqrt(u1), angle 2 pi u2, two uniform_unit
/// draws of `engine` (material_lottery.hpp), in that order.
Eigen::Vector3d random_point_in_disc(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& u,
                                     const Eigen::Vector3d& w, std::mt19937_64& engine);

/// Particle k becomes an abrasive grain (FluidMaterial::is_grain) at x moving
/// at v: material kAbrasive, the grain's reference density and mass, contact
/// radius d / 2, smoothing length h (the water's, so that h stays uniform).
void set_grain(Particles& particles, std::size_t k, std::int64_t id, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
               const FluidMaterial& grain, double h);

/// Contact radius of a particle of material m made on a lattice of `spacing`:
/// particle_diameter / 2 if the material sets one, else spacing / 2.
double contact_radius(const FluidMaterial& m, double spacing);

/// Appends one jet column to `particles`: the disc lattice in layers at
/// (k + 1/2) spacing behind the tip, k = 0..round(length/spacing)-1, over
/// `length` along -direction. Materials by the randomized algorithm
/// (material_lottery.hpp, assign_materials with `seed`): a share
/// abrasive_volume_fraction of the N particles (equal lattice volumes, so
/// count = volume fraction) is abrasive. Every particle gets the site volume
/// V = pi (D/2)^2 length / N, so that the column's volume is exactly the
/// nominal one, mass = rho_ref(material) V, rho = rho_ref, e = 0,
/// h = h_over_spacing spacing, and velocity speed direction + traverse.
/// Ids continue from the current count. Throws std::invalid_argument for a
/// bad column (validate_jet_column).
/// With abrasive grains (Config::has_grains) every site is water, of mass
/// rho_w (1 - phi) V, so that the water carries its share of the column, and
/// round(phi pi (D/2)^2 length / V_g) grains of volume V_g = pi d^3 / 6 and
/// mass rho_a V_g follow the water sites, at points drawn uniformly in the
/// cylinder (std::mt19937_64 with `seed`, uniform_unit: radius R sqrt(u1),
/// angle 2 pi u2, depth length u3), with the water's h and velocity: the
/// column carries the abrasive volume fraction phi of grains.
void append_jet_column(const JetColumn& jet, const Config& config, std::uint64_t seed, Particles& particles);

/// Appends a fluid block: lattice points lo + (i + 1/2) spacing inside
/// [lo, hi], mass = rho_ref spacing^3, at rest density, moving with velocity.
void append_fluid_block(const FluidBlock& block, const Config& config, Particles& particles);

/// All jets, then all blocks, of the configuration; ids 0..N-1. Jet j draws
/// its materials with seed config.seed + j.
Particles generate_initial_particles(const Config& config);

}  // namespace awj::sph
