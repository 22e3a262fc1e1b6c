#include "sph_solver/neighbour_grid.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sph_solver/parallel.hpp"

namespace awj::sph {
namespace {

// floor(offset / cell) as an integer; capped so that an absurdly large box
// cannot overflow the conversion (such particles just share far cells).
// for_each_slot_range_near computes the same offset * inverse_cell_size, so a
// point and its cell agree bitwise.
std::int64_t cell_coordinate(double offset, double inverse_cell_size) {
  const double cell = std::floor(offset * inverse_cell_size);
  return static_cast<std::int64_t>(std::min(cell, 1.0e18));
}

}  // namespace

void NeighbourGrid::build(const Particles& particles, double reach) {
  build(particles.x.data(), particles.y.data(), particles.z.data(), particles.size(), reach);
}

void NeighbourGrid::build(const double* x, const double* y, const double* z, std::size_t n, double reach) {
  assert(reach > 0.0 && std::isfinite(reach));
  if (n > std::numeric_limits<std::uint32_t>::max() - 1) throw std::length_error("NeighbourGrid: too many particles for 32-bit indices");
  const auto count = static_cast<std::ptrdiff_t>(n);

  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min, z_min = x_min;
  double x_max = -x_min, y_max = -x_min, z_max = -x_min;
  std::size_t non_finite = 0;
#pragma omp parallel for reduction(min : x_min, y_min, z_min) reduction(max : x_max, y_max, z_max) reduction(+ : non_finite) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i])) {
      ++non_finite;
      continue;
    }
    x_min = std::min(x_min, x[i]); x_max = std::max(x_max, x[i]);
    y_min = std::min(y_min, y[i]); y_max = std::max(y_max, y[i]);
    z_min = std::min(z_min, z[i]); z_max = std::max(z_max, z[i]);
  }
  if (non_finite > 0) throw std::runtime_error("NeighbourGrid: " + std::to_string(non_finite) + " particle positions are not finite");

  particle_cell_.resize(n);
  particle_slot_.resize(n);
  sorted_particles_.resize(n);
  sorted_x_.resize(n); sorted_y_.resize(n); sorted_z_.resize(n);
  reach_ = reach;
  if (n == 0) {
    hashed_ = false; nx_ = ny_ = nz_ = 0; cell_count_ = 0;
    inverse_cell_size_ = cells_per_reach / reach;
    cell_start_.assign(1, 0);
    return;
  }

  origin_[0] = x_min; origin_[1] = y_min; origin_[2] = z_min;
  // Dense cells of reach/2; cell counts as doubles first: a huge box must not
  // overflow the integers.
  auto cells = [&](double extent, double inverse) { return std::floor(extent * inverse) + 1.0; };
  double inv = cells_per_reach / reach;
  hashed_ = cells(x_max - x_min, inv) * cells(y_max - y_min, inv) * cells(z_max - z_min, inv) > max_dense_cells;
  if (hashed_) {
    inv = 1.0 / reach;  // hashed: cells of the reach, the 27-bucket stencil
    std::size_t buckets = 1024;
    while (buckets < 2 * n) buckets *= 2;
    cell_count_ = buckets;
    bucket_mask_ = buckets - 1;
    nx_ = ny_ = nz_ = 0;
  } else {
    nx_ = static_cast<std::int64_t>(cells(x_max - x_min, inv));
    ny_ = static_cast<std::int64_t>(cells(y_max - y_min, inv));
    nz_ = static_cast<std::int64_t>(cells(z_max - z_min, inv));
    cell_count_ = static_cast<std::size_t>(nx_ * ny_ * nz_);
  }
  inverse_cell_size_ = inv;

#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    auto ix = cell_coordinate(x[i] - x_min, inv);
    auto iy = cell_coordinate(y[i] - y_min, inv);
    auto iz = cell_coordinate(z[i] - z_min, inv);
    if (!hashed_) {
      // Rounding at the upper face of the box can give nx_; clamp back.
      ix = std::min(ix, nx_ - 1); iy = std::min(iy, ny_ - 1); iz = std::min(iz, nz_ - 1);
      particle_cell_[i] = static_cast<std::uint32_t>((iz * ny_ + iy) * nx_ + ix);
    } else {
      particle_cell_[i] = static_cast<std::uint32_t>(bucket_of(ix, iy, iz));
    }
  }

  // Counting sort (sequential: O(N + cells), cheap next to the rate loop).
  cell_fill_.assign(cell_count_, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_fill_[particle_cell_[i]];
  cell_start_.resize(cell_count_ + 1);
  cell_start_[0] = 0;
  for (std::size_t c = 0; c < cell_count_; ++c) {
    cell_start_[c + 1] = cell_start_[c] + cell_fill_[c];
    cell_fill_[c] = cell_start_[c];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t slot = cell_fill_[particle_cell_[i]]++;
    sorted_particles_[slot] = static_cast<std::uint32_t>(i);
    particle_slot_[i] = slot;
  }
#pragma omp parallel for schedule(static) if (count >= kMinParallelParticles)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    const std::uint32_t i = sorted_particles_[k];
    sorted_x_[k] = x[i]; sorted_y_[k] = y[i]; sorted_z_[k] = z[i];
  }
}

}  // namespace awj::sph
