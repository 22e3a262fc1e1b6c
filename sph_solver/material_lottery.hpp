#pragma once
// Randomized material assignment of the jet particles, Wang et al. 2010
// (Chin. J. Mech. Eng. 23), section 3.3: the volume percentages of abrasive
// and water follow from their volume flows, and a randomized algorithm gives
// each SPH particle one of the two materials so that the percentage is met
// and the abrasive spreads through the jet.
//
// Reproducible on every platform: the engine is std::mt19937_64, whose output
// sequence the C++ standard fixes; the uniform integers and the shuffle are
// written here because std::uniform_int_distribution and std::shuffle are
// implementation-defined.

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "sph_solver/config.hpp"

namespace awj::sph {

/// Material of one jet particle, stored as one byte per particle; the same
/// codes as kWater / kAbrasive of config.hpp (indices of Particles::material).
enum class MaterialCode : std::uint8_t {
  water = kWater,
  abrasive = kAbrasive,
};

/// The byte that stands for `code` in material arrays.
constexpr std::uint8_t material_byte(MaterialCode code) { return static_cast<std::uint8_t>(code); }

/// Fraction of particles that must be abrasive to give abrasive volume fraction
/// `volume_fraction` when one abrasive particle has volume V_a and one water
/// particle V_w (Wang et al. 2010, 3.3: numbers from volume percentages):
///   f = (phi / V_a) / (phi / V_a + (1 - phi) / V_w).
/// Equal volumes give f = phi. Throws std::invalid_argument unless
/// phi in [0, 1] and both volumes are finite and > 0.
double abrasive_count_fraction(double volume_fraction, double abrasive_particle_volume, double water_particle_volume);

/// round(total * count_fraction), halves away from zero: the abrasive count of
/// `total` particles. Throws unless count_fraction is in [0, 1].
std::uint64_t abrasive_count(std::uint64_t total, double count_fraction);

/// Uniform integer in [0, bound), bound >= 1, from `engine`: rejection of the
/// lowest 2^64 mod bound outputs, then the remainder (the method of OpenBSD's
/// arc4random_uniform; Lemire 2019, ACM TOMACS 29(1), article 3). Unbiased,
/// and the same on every standard library.
std::uint64_t uniform_below(std::mt19937_64& engine, std::uint64_t bound);

/// Uniform double in [0, 1) from the top 53 bits of one engine output: the
/// same on every standard library (std::uniform_real_distribution is not).
inline double uniform_unit(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

/// Fisher-Yates shuffle (Knuth, TAOCP vol. 2, Algorithm 3.4.2 P; Durstenfeld
/// 1964): for i = n-1 down to 1, swap values[i] with values[uniform_below(i+1)].
void fisher_yates_shuffle(std::span<std::uint8_t> values, std::mt19937_64& engine);

/// One column of particles: writes exactly abrasive_count(out.size(),
/// count_fraction) abrasive codes into `out`, the rest water, at random sites.
/// Algorithm, fixed for reproducibility: std::mt19937_64 engine(seed); the
/// first k entries abrasive, the rest water; fisher_yates_shuffle(out, engine).
/// Every arrangement of the k abrasive particles is equally likely.
void assign_materials(std::span<std::uint8_t> out, double count_fraction, std::uint64_t seed);

/// assign_materials into a new vector of `count` entries.
std::vector<std::uint8_t> assign_materials(std::size_t count, double count_fraction, std::uint64_t seed);

/// Materials for a continuous inlet that emits one layer of particles at a
/// time. After every layer the cumulative abrasive count is
/// abrasive_count(cumulative total, count_fraction), so it stays within 1/2 of
/// count_fraction * total: the rounding error is carried into the next layer
/// rather than repeated in each. Within a layer the abrasive sites are placed
/// as in assign_materials, with one engine seeded once for the whole stream;
/// a stream whose first layer has n sites gives the same layer as
/// assign_materials(n, count_fraction, seed).
class MaterialStream {
 public:
  /// Throws std::invalid_argument unless count_fraction is in [0, 1].
  MaterialStream(double count_fraction, std::uint64_t seed);

  /// Fills `out` (one entry per site of the next layer) with material bytes.
  void assign_layer(std::span<std::uint8_t> out);

  double count_fraction() const { return count_fraction_; }
  std::uint64_t total_assigned() const { return total_; }
  std::uint64_t abrasive_assigned() const { return abrasive_; }
  /// The engine and the counts, for checkpoints (solver_state.hpp).
  template <class Visitor>
  void visit_state(Visitor& v);

 private:
  double count_fraction_;
  std::mt19937_64 engine_;
  std::uint64_t total_ = 0;
  std::uint64_t abrasive_ = 0;
};

}  // namespace awj::sph
