// Cell-linked list against brute force, dense and hashed.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "sph_solver/neighbour_grid.hpp"

namespace awj::sph {
namespace {

std::vector<std::pair<std::size_t, std::size_t>> grid_pairs(const NeighbourGrid& grid, const Particles& q, double reach) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < q.size(); ++i) {
    std::size_t visits_of_self = 0;
    grid.for_each_candidate(i, [&](std::uint32_t j) {
      if (j == i) { ++visits_of_self; return; }
      const double dx = q.x[i] - q.x[j], dy = q.y[i] - q.y[j], dz = q.z[i] - q.z[j];
      if (dx * dx + dy * dy + dz * dz < reach * reach) pairs.emplace_back(i, j);
    });
    EXPECT_EQ(visits_of_self, 1u);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::vector<std::pair<std::size_t, std::size_t>> brute_force_pairs(const Particles& q, double reach) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < q.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (i == j) continue;
      const double dx = q.x[i] - q.x[j], dy = q.y[i] - q.y[j], dz = q.z[i] - q.z[j];
      if (dx * dx + dy * dy + dz * dz < reach * reach) pairs.emplace_back(i, j);
    }
  return pairs;
}

// Two clusters: close together -> dense grid; 10 m apart with 1 mm cells
// (1e13 cells for the box) -> hashed. Both must give exactly the brute-force
// pairs, each once.
TEST(NeighbourGrid, NeighbourGridFindsExactlyTheBruteForcePairsDenseAndHashed) {
  for (double separation : {3e-3, 10.0}) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Particles q;
    q.resize(600);
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double shift = i % 2 == 0 ? 0.0 : separation;
      q.x[i] = shift + 5e-3 * unit(random);
      q.y[i] = shift + 5e-3 * unit(random);
      q.z[i] = -shift + 5e-3 * unit(random);
    }
    const double reach = 1e-3;
    NeighbourGrid grid;
    grid.build(q, reach);
    EXPECT_EQ(grid.is_hashed(), separation > 1.0);
    EXPECT_EQ(grid_pairs(grid, q, reach), brute_force_pairs(q, reach)) << "separation " << separation;
  }
}

}  // namespace
}  // namespace awj::sph
