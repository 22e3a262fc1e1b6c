// The paper's study (Wang et al. 2010, sect. 4) at coarse resolution: the
// sweep command runs the pressure series 100, 200, 350 MPa and the traverse
// family at 400 mm/min on cases/awjm_coarse_*.textproto through
// run_coupled.sh, and writes its table and plots. One sweep serves every
// check, so this is one test. (One traverse rate: in 30 us the jet moves
// 0.2 um at 400 mm/min, so a second rate would add a run that says nothing
// new about the traverse, and the suite's time.)
// References and tolerances (the acceptance bounds):
// - the coupled energy balance of every run closes within 1 % of the jet's
//   kinetic energy lost (coupler/coupling/energy_balance.hpp), and the
//   contact, a passive interface, takes energy rather than making it: its
//   energy is above -5 % of the same;
// - the garnet grains reach the steel at speed: at 100 MPa their mean normal
//   speed at first contact is at least 0.7 of the mixture velocity (a #80
//   grain's quadratic-drag relaxation length in water, (4/3)(rho_p/rho_w)
//   d / C_D, about 2 mm, is four times the jet's radius, so the stagnation
//   layer slows it little);
// - the momentum the jet lost, from the particles' velocities (and what left
//   the region), equals the time integral of the contact force the coupler
//   reports within 1 % (Newton's third law: the coupler hands both sides
//   equal and opposite forces);
// - the 100 MPa run takes under 2 minutes and erodes target material;
// - the cut deepens with pressure (the paper's Fig. 6): the eroded volume and
//   the largest depth of penetration of the run and the mean depth under the
//   jet (over the 1.02 mm footprint) increase from 100 to 200 to 350 MPa.
//   The final depth on the axis is printed, not compared: it moves
//   in whole eroded layers of the 0.055 mm cells there, and at 100 and
//   200 MPa it can end in the same layer while the crater widens.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "run_support.hpp"

namespace awj::system_test {
namespace {

constexpr double kEnergyTolerance = 0.01;
constexpr double kContactEnergyTolerance = 0.05;
constexpr double kImpactSpeedFraction = 0.7;
constexpr double kMomentumTolerance = 0.01;
constexpr double kWallSecondsLimit = 120.0;

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, 8);
  return in.gcount() == 8 && std::string(head + 1, 3) == "PNG";
}

TEST(AwjmStudy, CoarseSweepErodesClosesItsBalancesAndCutsDeeperAtHigherPressure) {
  const std::string out = fresh_out_dir("awjm_sweep");
  const Result r = run("/usr/bin/python3 " + source_path("scripts/awjm_sweep.py") +
                       " --pressure-case " + source_path("cases/awjm_coarse_100MPa.textproto") +
                       " --traverse-case " + source_path("cases/awjm_coarse_traverse.textproto") +
                       " --pressures 100,200,350 --traverse-rates 400 --out " + out);
  std::printf("%s\n", r.output.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // The table and the plots.
  std::ifstream table(out + "/sweep.csv");
  std::string header, row;
  std::getline(table, header);
  EXPECT_NE(header.find("depth_mm"), std::string::npos) << header;
  int rows = 0;
  while (std::getline(table, row)) rows += !row.empty();
  EXPECT_EQ(rows, 4);
  for (const char* png : {"depth_vs_pressure", "depth_vs_traverse", "jet_velocity_vs_pressure", "depth_vs_time",
                          "contact_force_vs_time", "energy_balance_vs_time", "crater_profiles", "abrasive_impacts"})
    EXPECT_TRUE(is_png(out + "/" + png + ".png")) << png;

  // The 100 MPa run: time, erosion, energy, momentum.
  const std::string p100 = out + "/runs/awjm_p100";
  const double wall = json_number(p100, "coupler_summary.json", "wall_seconds");
  const double eroded = json_number(p100, "fem_solver_summary.json", "eroded_elements");
  const double lost = json_number(p100, "coupler_summary.json", "jet_kinetic_energy_lost");
  const double residual = json_number(p100, "coupler_summary.json", "residual");
  const double contact = json_number(p100, "coupler_summary.json", "contact_energy");
  std::printf("100 MPa: wall %.1f s, %g elements eroded, jet kinetic energy lost %.4g J, residual %.3g J (%.2f %%), "
              "contact energy %.4g J\n", wall, eroded, lost, residual, 100 * residual / lost, contact);
  EXPECT_LT(wall, kWallSecondsLimit);
  EXPECT_GE(eroded, 1);
  ASSERT_GT(lost, 0);
  EXPECT_GT(contact / lost, -kContactEnergyTolerance);
  for (const char* run : {"awjm_p100", "awjm_p200", "awjm_p350", "awjm_u400"}) {
    const std::string dir = out + "/runs/" + run;
    const double run_residual = json_number(dir, "coupler_summary.json", "residual");
    const double run_lost = json_number(dir, "coupler_summary.json", "jet_kinetic_energy_lost");
    EXPECT_LT(std::abs(run_residual) / run_lost, kEnergyTolerance) << run;
  }
  const double impacts = json_number(p100, "sph_solver_summary.json", "count");
  const double impact_speed = json_number(p100, "sph_solver_summary.json", "mean_normal_speed_over_mixture_velocity");
  std::printf("100 MPa: %g abrasive grains reached the target at a mean normal speed of %.3f of the mixture velocity\n",
              impacts, impact_speed);
  EXPECT_GE(impacts, 10);
  EXPECT_GE(impact_speed, kImpactSpeedFraction);

  const auto p0 = json_numbers(p100 + "/sph_solver_summary.json", "momentum_initial");
  const auto p1 = json_numbers(p100 + "/sph_solver_summary.json", "momentum_final");
  const auto removed = json_numbers(p100 + "/sph_solver_summary.json", "removed_momentum");
  const auto emitted = json_numbers(p100 + "/sph_solver_summary.json", "emitted_momentum");
  const auto impulse = json_numbers(p100 + "/coupler_summary.json", "impulse_on_surface");
  ASSERT_EQ(impulse.size(), 3u);
  double difference = 0, size = 0;
  for (int i = 0; i < 3; ++i) {
    const double jet_lost = p0[i] - p1[i] - removed[i] + emitted[i];
    difference += std::pow(jet_lost - impulse[i], 2);
    size += impulse[i] * impulse[i];
  }
  std::printf("momentum the jet lost against the contact impulse: relative difference %.3g\n",
              std::sqrt(difference / size));
  EXPECT_GT(std::sqrt(size), 0.1 * std::abs(p0[2]));  // the jet really hit
  EXPECT_LT(std::sqrt(difference / size), kMomentumTolerance);

  // The cut against pressure.
  std::vector<double> depth, deepest, mean, volume;
  for (const char* run : {"awjm_p100", "awjm_p200", "awjm_p350"}) {
    const std::string dir = out + "/runs/" + run;
    depth.push_back(json_number(dir, "fem_solver_summary.json", "penetration_depth"));
    deepest.push_back(json_number(dir, "fem_solver_summary.json", "penetration_depth_max"));
    mean.push_back(json_number(dir, "fem_solver_summary.json", "mean_depth"));
    volume.push_back(json_number(dir, "fem_solver_summary.json", "eroded_volume"));
  }
  for (int k = 0; k < 3; ++k)
    std::printf("%s MPa: depth %.4g mm, largest depth %.4g mm, mean depth under the jet %.4g mm, eroded volume "
                "%.4g mm^3\n",
                k == 0 ? "100" : k == 1 ? "200" : "350", 1e3 * depth[k], 1e3 * deepest[k], 1e3 * mean[k],
                1e9 * volume[k]);
  EXPECT_GT(depth[0], 0);
  for (int k = 1; k < 3; ++k) {
    EXPECT_GT(deepest[k], deepest[k - 1]) << k;
    EXPECT_GT(mean[k], mean[k - 1]) << k;
    EXPECT_GT(volume[k], volume[k - 1]) << k;
  }
}

}  // namespace
}  // namespace awj::system_test
