// The erosion mesh study at suite size: scripts/mesh_convergence.py runs
// cases/awjm_mesh_study at 100 MPa (the coarse AWJM jet, grains and contact on a small
// fully integrated block) on three meshes refined by 1.5 (smallest cells
// 0.11, 0.075, 0.050 mm) and prints each quantity's change from mesh to mesh
// and its observed order (Roache 1998).
// Reference and tolerance (the acceptance bounds):
// - the crater's depth, as the mean depth under the 1.02 mm jet (the crater's
//   volume under the footprint over its area), and the eroded volume of the
//   two finest meshes agree within 10 % of the finer;
// - every run's coupled energy residual is under 1 % of the jet's kinetic
//   energy lost (coupler/coupling/energy_balance.hpp).
// The depth on the axis and the plastic work are printed, not compared: the
// first is one node, in whole eroded layers, and whether a grain struck the
// axis; the second falls as a finer mesh deletes the most strained material
// sooner (MAT_003's strain threshold; docs/awjm.md, "Is the crater
// mesh-converged?").
// At 100 MPa only: the same scene at 200 MPa changes its eroded volume by
// -47 % between the two finest meshes (docs/awjm.md), so this test guards
// what the case reaches, not a convergence of the erosion model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "run_support.hpp"

namespace awj::system_test {
namespace {

constexpr double kConvergenceTolerance = 0.10;
constexpr double kEnergyTolerance = 0.01;
constexpr int kMeshes = 3;

TEST(ErosionConvergence, At100MPaTheMeanDepthAndErodedVolumeOfTheTwoFinestOfThreeMeshesAgreeWithinTenPercent) {
  const std::string out = fresh_out_dir("erosion_convergence");
  const Result r = run("/usr/bin/python3 " + source_path("scripts/mesh_convergence.py") + " --case " +
                       source_path("cases/awjm_mesh_study.textproto") + " --levels 3 --ratio 1.5 --out " + out);
  std::printf("%s\n", r.output.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.output;

  double mean[kMeshes], eroded[kMeshes];
  for (int k = 0; k < kMeshes; ++k) {
    const std::string run_dir = out + "/runs/awjm_mesh_study_m" + std::to_string(k);
    mean[k] = json_number(run_dir, "fem_solver_summary.json", "mean_depth");
    eroded[k] = json_number(run_dir, "fem_solver_summary.json", "eroded_volume");
    const double residual = json_number(run_dir, "coupler_summary.json", "residual");
    const double lost = json_number(run_dir, "coupler_summary.json", "jet_kinetic_energy_lost");
    ASSERT_GT(lost, 0) << run_dir;
    EXPECT_LT(std::abs(residual) / lost, kEnergyTolerance) << run_dir;
  }
  const int fine = kMeshes - 1, finer = kMeshes - 2;
  ASSERT_GT(mean[fine], 0);
  ASSERT_GT(eroded[fine], 0);  // the finest mesh erodes: the comparison is not of two zeros
  const double mean_change = (mean[fine] - mean[finer]) / mean[fine];
  const double eroded_change = (eroded[fine] - eroded[finer]) / eroded[fine];
  std::printf("meshes %d and %d: mean depth under the jet %.4g and %.4g mm (%+.1f %%), eroded volume %.4g and "
              "%.4g mm^3 (%+.1f %%)\n",
              finer, fine, 1e3 * mean[finer], 1e3 * mean[fine], 100 * mean_change, 1e9 * eroded[finer],
              1e9 * eroded[fine], 100 * eroded_change);
  EXPECT_LT(std::abs(mean_change), kConvergenceTolerance);
  EXPECT_LT(std::abs(eroded_change), kConvergenceTolerance);
}

}  // namespace
}  // namespace awj::system_test
