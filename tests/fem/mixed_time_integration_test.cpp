// The mixed time integration (fem_solver/time_levels.hpp): a bar graded
// along its length, struck at its fine end by a piston, against the same
// bar at a single rate.
// References: a step in velocity V0 at x = 0 of a bar in uniaxial strain
// runs at c_p = sqrt((lambda + 2 mu) / rho) with the particle velocity V0
// behind it (Graff 1975, Wave Motion in Elastic Solids, Sec. 1.4); the work
// of the piston is what the bar holds (energy_balance.hpp). The front's
// arrival against c_p itself is the single-rate solver's test
// (bar_impact_test.cpp). Tolerances (the
// acceptance of issue "Fast"): the energy account closes to 0.5 % of the
// work put in, and the front's arrival at mid-length agrees with the
// single-rate solver's to 1 %.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "fem_solver/elastic_material.hpp"
#include "fem_solver/solver.hpp"
#include "fem_solver/time_levels.hpp"
#include "test_support.hpp"

namespace awj::fem {
namespace {

constexpr double kEnergyTolerance = 0.005;   // of the work put in
constexpr double kArrivalTolerance = 0.01;   // of the single-rate arrival time
constexpr double kLength = 0.05, kWidth = 4e-3, kPistonSpeed = 1.0;

// 64 bricks along x growing linearly from the struck end to 16 times its
// size (0.09 to 1.5 mm), one 4 mm brick across, lateral motion held.
Config graded_bar(int max_time_level) {
  Config c;
  c.mesh.x = {0.0, kLength, 64, true, 0.0, 16.0};
  c.mesh.y = {0.0, kWidth, 1};
  c.mesh.z = {0.0, kWidth, 1};
  FixedNodes lateral;
  lateral.region = {Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1)};
  lateral.y = lateral.z = true;
  c.fixed.push_back(lateral);
  c.max_time_level = max_time_level;
  return c;
}

struct StruckBar {
  double arrival = -1;  // when the mid-length node's velocity first reaches V0 / 2 (interpolated)
  EnergyBalance energy;
  long long updates = 0, steps = 0;
  std::vector<unsigned char> levels;
};

// The piston holds the nodes of x = 0 at V0 along x until t_end.
StruckBar strike(int max_time_level, double t_end) {
  Solver solver(graded_bar(max_time_level));
  const Nodes& n = solver.nodes();
  int station = -1;
  for (int k = 0; k < n.size(); ++k) {
    if (n.x0[k] == 0) solver.prescribe_velocity(k, Eigen::Vector3d(kPistonSpeed, 0, 0));
    if (station < 0 || std::abs(n.x0[k] - 0.5 * kLength) < std::abs(n.x0[station] - 0.5 * kLength)) station = k;
  }
  StruckBar out;
  out.levels = solver.element_time_levels();
  while (solver.time() < t_end) {
    const double t0 = solver.time(), v0 = solver.nodes().vx[station];
    solver.step(solver.stable_dt());
    const double v1 = solver.nodes().vx[station];
    if (out.arrival < 0 && v1 >= 0.5 * kPistonSpeed)
      out.arrival = t0 + (solver.time() - t0) * (0.5 * kPistonSpeed - v0) / (v1 - v0);
  }
  out.energy = solver.energy_balance();
  out.updates = solver.element_updates();
  out.steps = solver.steps();
  return out;
}

double p_wave_speed_of_steel() { return p_wave_speed(ElasticMaterial{}); }

TEST(MixedTimeIntegration, TheGradedBarHasFourLevelsFromTheStruckEndOut) {
  const StruckBar bar = strike(3, 0);
  // Bricks from s to 16 s: level floor(log2(size / (1.25 s))), 0 at x = 0,
  // 3 at the far end (time_levels.hpp).
  EXPECT_EQ(bar.levels.front(), 0);
  EXPECT_EQ(bar.levels.back(), 3);
  EXPECT_TRUE(std::is_sorted(bar.levels.begin(), bar.levels.end()));
}

TEST(MixedTimeIntegration, AStruckBarClosesItsEnergyAndItsFrontArrivesWithTheSingleRatesFront) {
  const double c = p_wave_speed_of_steel();
  // Past the far end's reflection (at L / c) and back through the coarse
  // levels to mid-length.
  const double t_end = 1.4 * kLength / c;
  const StruckBar single = strike(0, t_end);
  const StruckBar mixed = strike(3, t_end);
  ASSERT_GT(single.arrival, 0);
  ASSERT_GT(mixed.arrival, 0);
  EXPECT_NEAR(mixed.arrival / single.arrival, 1.0, kArrivalTolerance);
  EXPECT_LT(std::abs(single.energy.relative_error()), kEnergyTolerance);
  EXPECT_LT(std::abs(mixed.energy.relative_error()), kEnergyTolerance);
  EXPECT_GT(mixed.energy.external_work, 0.9 * single.energy.external_work);
  // The same steps, fewer element updates: an element of level k is updated
  // every 2^k steps.
  EXPECT_EQ(mixed.steps, single.steps);
  double per_step = 0;
  for (unsigned char k : mixed.levels) per_step += std::ldexp(1.0, -k);
  EXPECT_NEAR(static_cast<double>(mixed.updates) / (per_step * mixed.steps), 1.0, 0.01);
  EXPECT_LT(mixed.updates, single.updates);
}

TEST(MixedTimeIntegration, AFreeGradedBlockKeepsItsMomentumExactly) {
  // Random velocities on a block graded in all three directions: each
  // element's impulses sum to zero (time_levels.hpp).
  Config c;
  c.mesh.x = {0.0, 0.02, 12, true, 0.0, 16.0};
  c.mesh.y = {0.0, 0.02, 12, true, 0.0, 16.0};
  c.mesh.z = {0.0, 0.01, 8, true, 0.0, 16.0};
  c.max_time_level = 3;
  Solver solver(c);
  Nodes& n = solver.nodes_mutable();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  for (int k = 0; k < n.size(); ++k) n.vx[k] = speed(rng), n.vy[k] = speed(rng), n.vz[k] = speed(rng);
  const Eigen::Vector3d p0 = solver.momentum();
  double total_mass = 0;
  for (double m : n.mass) total_mass += m;
  for (int s = 0; s < 100; ++s) solver.step(solver.stable_dt());
  EXPECT_LT((solver.momentum() - p0).norm(), 1e-12 * total_mass);
  const auto& levels = solver.element_time_levels();
  EXPECT_EQ(*std::max_element(levels.begin(), levels.end()), 3);
}

TEST(MixedTimeIntegration, OnAUniformMeshEveryElementIsAtLevelZeroAndTheResultIsTheSingleRates) {
  Config c = graded_bar(0);
  c.mesh.x.refined = false;
  Solver single(c);
  c.max_time_level = 3;
  Solver mixed(c);
  for (Solver* s : {&single, &mixed}) {
    Nodes& n = s->nodes_mutable();
    for (int k = 0; k < n.size(); ++k)
      if (n.x0[k] == 0) s->prescribe_velocity(k, Eigen::Vector3d(kPistonSpeed, 0, 0));
    for (int i = 0; i < 200; ++i) s->step(s->stable_dt());
  }
  const auto& levels = mixed.element_time_levels();
  EXPECT_EQ(*std::max_element(levels.begin(), levels.end()), 0);
  for (int k = 0; k < single.nodes().size(); ++k) {
    EXPECT_NEAR(mixed.nodes().x[k], single.nodes().x[k], 1e-15) << k;
    EXPECT_NEAR(mixed.nodes().vx[k], single.nodes().vx[k], 1e-12 * kPistonSpeed) << k;
  }
}

TEST(MixedTimeIntegration, ANodeThatCarriesAnExternalForceBringsItsElementsToLevelZeroAtTheCycleEnd) {
  Solver solver(graded_bar(3));
  const int far_node = solver.nodes().size() - 1;  // x = L: its element is at level 3
  ASSERT_EQ(solver.element_time_levels().back(), 3);
  solver.nodes_mutable().fx_ext[far_node] = -1.0;
  for (int s = 0; s < 8; ++s) solver.step(solver.stable_dt());  // one cycle of 2^3 steps
  EXPECT_EQ(solver.element_time_levels().back(), 0);
}

TEST(MixedTimeIntegration, LevelsAreTheLog2OfTheCriticalStepOverTheSmallestWithItsMarginCappedAndFineWhereLoaded) {
  // Level k where kLevelMargin 2^k <= critical / smallest (margin 1.25).
  const std::vector<double> critical = {2.5, 1.0, 4.9, 5.0, 100.0, 2.5, 0.5};
  const std::vector<unsigned char> eroded = {0, 0, 0, 0, 0, 0, 1};  // the 0.5 is eroded: not the smallest
  const std::vector<unsigned char> fine = {0, 0, 0, 0, 0, 1, 0};
  std::vector<unsigned char> level;
  const double none = std::numeric_limits<double>::infinity();
  EXPECT_EQ(assign_time_levels(critical, eroded, fine, 3, none, level), 1.0);
  EXPECT_EQ(level, (std::vector<unsigned char>{1, 0, 1, 2, 3, 0, 0}));
  // A fine step shorter than the smallest critical step (a coupling window)
  // leaves every element more room.
  std::vector<unsigned char> finer;
  EXPECT_EQ(assign_time_levels(critical, eroded, fine, 3, 0.5, finer), 0.5);
  EXPECT_EQ(finer, (std::vector<unsigned char>{2, 0, 2, 3, 3, 0, 0}));
  EXPECT_EQ(fine_stable_step(critical, eroded, level), 1.0);
  // The level-2 element distorts before the next assignment: the fine step
  // falls so that it still meets its own limit.
  std::vector<double> distorted = critical;
  distorted[3] = 3.6;
  EXPECT_DOUBLE_EQ(fine_stable_step(distorted, eroded, level), 0.9);
}

TEST(MixedTimeIntegration, WallsAndLevelsOutOfRangeAreRefused) {
  Config c = graded_bar(3);
  c.walls.push_back({});
  EXPECT_NE(test::rejection(c).find("does not take rigid walls"), std::string::npos);
  c = graded_bar(kMaxTimeLevel + 1);
  EXPECT_NE(test::rejection(c).find("max_time_level must lie in"), std::string::npos);
}

}  // namespace
}  // namespace awj::fem
