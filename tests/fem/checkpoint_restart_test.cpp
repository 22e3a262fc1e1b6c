// Checkpoint and restart of the FEM physics library (Solver::visit_state,
// fem_solver/solver_state.hpp): a solver run N windows, saved through the
// HDF5 checkpoint, and run M more windows agrees bit for bit with a fresh
// solver from the same Config that restores the checkpoint and runs the same
// M windows. Bit identity is compared with memcmp, never a tolerance; the
// tests run at one thread (OMP_NUM_THREADS=1, set by CTest), where the
// reductions' order is fixed.
//
// The scenes exercise what a step reads: plasticity with erosion (elements
// erode both before and after the checkpoint, so the surface revision and
// the dashpot faces change after it), the mixed time integration, a
// non-reflecting boundary, fully integrated elements, prescribed dofs, and
// external nodal forces that change every window, set the way the adapter
// sets the coupling forces (clear, set, advance_to the window end); the
// Johnson-Cook variant a rigid wall instead of the time levels.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "fem_solver/solver.hpp"
#include "fem_solver/solver_state.hpp"
#include "protocol/output/checkpoint_archive.hpp"

namespace awj::fem {
namespace {

namespace out = protocol::output;

// A 2 x 2 x 1 mm block, cells refined toward the centre of its top face
// (so that the time levels differ across the top), plastic with a low
// failure strain; dashpots below and on the top face, where their elements
// erode.
Config struck_block() {
  Config c;
  c.mesh.x = {-1e-3, 1e-3, 8, true, 0.0, 5.0};
  c.mesh.y = {-1e-3, 1e-3, 8, true, 0.0, 5.0};
  c.mesh.z = {-1e-3, 0.0, 4};
  c.material.plastic.enabled = true;
  c.material.plastic.yield_stress = 200e6;
  c.material.plastic.failure_strain = 0.08;
  VelocityRegion strike;
  strike.region.lo = Eigen::Vector3d(-0.3e-3, -0.3e-3, -1e-9);
  strike.region.hi = Eigen::Vector3d(0.3e-3, 0.3e-3, 1e-9);
  strike.velocity = Eigen::Vector3d(0, 0, -350);
  c.initial_velocity_regions.push_back(strike);
  FaceSet bottom;
  bottom.region.lo = Eigen::Vector3d(-1, -1, -1e-3);
  bottom.region.hi = Eigen::Vector3d(1, 1, -1e-3);
  c.non_reflecting.push_back(bottom);
  FaceSet top;
  top.region.lo = Eigen::Vector3d(-1, -1, 0);
  top.region.hi = Eigen::Vector3d(1, 1, 0);
  c.non_reflecting.push_back(top);
  FixedNodes sides;  // the x faces held in x
  sides.region.lo = Eigen::Vector3d(0.999e-3, -1, -1);
  sides.region.hi = Eigen::Vector3d(1, 1, 1);
  sides.x = true;
  c.fixed.push_back(sides);
  c.full_integration = true;
  c.full_integration_regions.push_back(Box{Eigen::Vector3d(0.5e-3, -1e-3, -1e-3), Eigen::Vector3d(1e-3, 1e-3, 0)});
  c.max_time_level = 3;
  return c;
}

// The same block in Johnson-Cook, single rate, resting on a rigid wall,
// refined toward its top face too and without dashpots there.
Config struck_block_johnson_cook() {
  Config c = struck_block();
  c.mesh.x = {-1e-3, 1e-3, 8, true, 0.0, 3.0};
  c.mesh.y = {-1e-3, 1e-3, 8, true, 0.0, 3.0};
  c.mesh.z = {-1e-3, 0.0, 5, true, 0.0, 3.0};
  c.non_reflecting.pop_back();  // no dashpots on the struck face: they would absorb the strike
  c.material.plastic.enabled = false;
  c.material.johnson_cook.enabled = true;
  c.material.johnson_cook.d1 = 0.35;  // brittle, so that elements erode within the test
  c.material.johnson_cook.d2 = 0.0;
  c.max_time_level = 0;
  c.walls.push_back(RigidWall{Eigen::Vector3d(0, 0, -1e-3), Eigen::Vector3d::UnitZ()});
  return c;
}

// The window length of both runs: a few fine steps each, so that a
// checkpoint falls inside a cycle of the time levels.
double window_of(const Config& c) { return 2.6 * Solver(c).stable_dt(); }

// Coupling forces on the top nodes, pushing down and sideways, changing
// every window (the adapter's read_forces: clear, set): under a load at the
// centre, where the elements erode, and one that traverses a coarse corner
// along x. The nodes that one leaves behind stay loaded for the time levels
// (their elements stay at level 0), which only the checkpoint can tell a
// restarted solver.
void set_window_forces(Solver& solver, int window) {
  solver.clear_external_forces();
  Nodes& n = solver.nodes_mutable();
  const double phase = 2 * std::numbers::pi * window / 7.0;
  const double centre = -0.8e-3 + 0.3e-3 * window;
  for (int k = 0; k < n.size(); ++k) {
    const bool on_top = n.z0[k] > -1e-9 && !solver.node_detached(k);
    const bool loaded = std::hypot(n.x0[k], n.y0[k]) < 0.45e-3 || std::hypot(n.x0[k] - centre, n.y0[k] + 0.8e-3) < 0.45e-3;
    if (!on_top || !loaded) continue;
    n.fx_ext[k] = 40.0 * std::sin(phase + n.x0[k] * 1e4);
    n.fy_ext[k] = 25.0 * std::cos(phase);
    n.fz_ext[k] = -300.0 * (1.0 + 0.5 * std::sin(phase));
  }
}

std::vector<double> account(const Solver& solver) {
  const EnergyBalance b = solver.energy_balance();
  return {b.kinetic, b.internal, b.hourglass, b.boundary_absorbed, b.external_work};
}

// Returns the energy account at each window end, as the adapter's history takes it.
std::vector<double> run_windows(Solver& solver, double window, int first, int count) {
  std::vector<double> energies;
  for (int w = first; w < first + count; ++w) {
    set_window_forces(solver, w);
    solver.advance_to((w + 1) * window);
    const std::vector<double> now = account(solver);
    energies.insert(energies.end(), now.begin(), now.end());
  }
  return energies;
}

std::string temporary_checkpoint(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("awj_fem_" + name + "_" + std::to_string(::getpid()) + ".h5"))
      .string();
}

void save(Solver& solver, const std::string& path) {
  out::CheckpointWriter archive(path);
  out::CheckpointSaver saver(archive, "solver.");
  solver.visit_state(saver);
  archive.commit();
}

void restore(Solver& solver, const std::string& path) {
  const out::CheckpointReader archive(path);
  out::CheckpointLoader loader(archive, "solver.");
  solver.visit_state(loader);
}

// Equal bit for bit; names the first index that differs.
template <class T>
void expect_same_bits(const std::vector<T>& a, const std::vector<T>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  if (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0) return;
  std::size_t i = 0;
  while (std::memcmp(&a[i], &b[i], sizeof(T)) == 0) ++i;
  ADD_FAILURE() << what << " differs first at index " << i << ": " << +a[i] << " vs " << +b[i];
}

void expect_same_bits(double a, double b, const std::string& what) {
  expect_same_bits(std::vector<double>{a}, std::vector<double>{b}, what);
}

void expect_identical(const Solver& a, const Solver& b, int walls) {
  const Nodes& na = a.nodes();
  const Nodes& nb = b.nodes();
  for (auto [name, field] : {std::pair{"x", &Nodes::x}, {"y", &Nodes::y}, {"z", &Nodes::z}, {"vx", &Nodes::vx},
                             {"vy", &Nodes::vy}, {"vz", &Nodes::vz}, {"ax", &Nodes::ax}, {"ay", &Nodes::ay},
                             {"az", &Nodes::az}})
    expect_same_bits(na.*field, nb.*field, std::string("node ") + name);
  const ElementState& ea = a.element_state();
  const ElementState& eb = b.element_state();
  for (auto [name, field] :
       {std::pair{"sxx", &ElementState::sxx}, {"syy", &ElementState::syy}, {"szz", &ElementState::szz},
        {"sxy", &ElementState::sxy}, {"syz", &ElementState::syz}, {"szx", &ElementState::szx},
        {"volume", &ElementState::volume}, {"bxx", &ElementState::bxx}, {"plastic_strain", &ElementState::plastic_strain},
        {"temperature", &ElementState::temperature}, {"damage", &ElementState::damage},
        {"internal_energy", &ElementState::internal_energy}, {"hourglass_energy", &ElementState::hourglass_energy}})
    expect_same_bits(ea.*field, eb.*field, std::string("element ") + name);
  expect_same_bits(ea.eroded, eb.eroded, "element eroded");
  expect_same_bits(a.element_time_levels(), b.element_time_levels(), "element time levels");

  const EnergyBalance ba = a.energy_balance(), bb = b.energy_balance();
  for (auto [name, term] :
       {std::pair{"kinetic", &EnergyBalance::kinetic}, {"internal", &EnergyBalance::internal},
        {"hourglass", &EnergyBalance::hourglass}, {"plastic_work", &EnergyBalance::plastic_work},
        {"eroded_kinetic", &EnergyBalance::eroded_kinetic}, {"eroded_internal", &EnergyBalance::eroded_internal},
        {"eroded_hourglass", &EnergyBalance::eroded_hourglass}, {"boundary_absorbed", &EnergyBalance::boundary_absorbed},
        {"external_work", &EnergyBalance::external_work}, {"kinetic0", &EnergyBalance::kinetic0},
        {"internal0", &EnergyBalance::internal0}})
    expect_same_bits(ba.*term, bb.*term, std::string("energy ") + name);
  expect_same_bits(a.coupling_work(), b.coupling_work(), "coupling work");
  expect_same_bits(a.eroded_mass(), b.eroded_mass(), "eroded mass");
  for (int c = 0; c < 3; ++c) expect_same_bits(a.eroded_momentum()[c], b.eroded_momentum()[c], "eroded momentum");
  expect_same_bits(a.time(), b.time(), "time");
  expect_same_bits(a.stable_dt(), b.stable_dt(), "stable step");
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.element_updates(), b.element_updates());
  EXPECT_EQ(a.eroded_elements(), b.eroded_elements());
  EXPECT_EQ(a.detached_nodes(), b.detached_nodes());
  EXPECT_EQ(a.surface_revision(), b.surface_revision());
  EXPECT_EQ(a.surface_faces(), b.surface_faces());
  EXPECT_EQ(a.non_reflecting_faces(), b.non_reflecting_faces());
  for (int w = 0; w < walls; ++w) {
    for (int c = 0; c < 3; ++c) expect_same_bits(a.wall_force(w)[c], b.wall_force(w)[c], "wall force");
    expect_same_bits(a.wall_impulse_normal(w), b.wall_impulse_normal(w), "wall impulse");
  }
}

// Runs N windows, checkpoints, runs M more; a fresh solver restores and
// runs the same M. Returns the eroded counts at the checkpoint and the end.
struct Counts {
  int at_checkpoint = 0, at_end = 0;
};
Counts expect_restart_is_bit_identical(const Config& config, int n, int m, const std::string& name) {
  const double window = window_of(config);
  const std::string path = temporary_checkpoint(name);
  Solver uninterrupted(config);
  run_windows(uninterrupted, window, 0, n);
  save(uninterrupted, path);
  const std::vector<double> at_checkpoint = account(uninterrupted);
  if (config.max_time_level > 0) {  // after an odd step: the level-1 intervals are in progress
    EXPECT_NE(uninterrupted.steps() % 2, 0) << "the checkpoint falls where every level is synchronised";
  }
  Counts counts{uninterrupted.eroded_elements(), 0};
  const std::vector<double> energies = run_windows(uninterrupted, window, n, m);
  counts.at_end = uninterrupted.eroded_elements();

  Solver restarted(config);
  restore(restarted, path);
  // What it reports at once: the kinetic energy reads the levels in progress.
  expect_same_bits(account(restarted), at_checkpoint, "energy account at the checkpoint");
  expect_same_bits(run_windows(restarted, window, n, m), energies, "energy account at the window ends");
  std::filesystem::remove(path);
  expect_identical(uninterrupted, restarted, static_cast<int>(config.walls.size()));
  return counts;
}

TEST(CheckpointRestart, APlasticErodingBlockWithTimeLevelsAndDashpotsGoesOnBitForBitAfterARestore) {
  const Config config = struck_block();
  {  // the scene is what it claims: coarse levels and dashpots from the start
    const Solver s(config);
    EXPECT_GT(*std::max_element(s.element_time_levels().begin(), s.element_time_levels().end()), 0);
    EXPECT_FALSE(s.non_reflecting_faces().empty());
    EXPECT_FALSE(s.fully_integrated_elements().empty());
  }
  {  // dashpot faces erode before the checkpoint
    Solver s(config);
    const std::size_t faces = s.non_reflecting_faces().size();
    run_windows(s, window_of(config), 0, 6);
    EXPECT_LT(s.non_reflecting_faces().size(), faces);
  }
  const Counts eroded = expect_restart_is_bit_identical(config, 7, 30, "plastic");
  EXPECT_GT(eroded.at_checkpoint, 0) << "no element eroded before the checkpoint";
  EXPECT_GT(eroded.at_end, eroded.at_checkpoint) << "no element eroded after the checkpoint";
}

TEST(CheckpointRestart, AJohnsonCookBlockOnARigidWallGoesOnBitForBitAfterARestore) {
  const Counts eroded = expect_restart_is_bit_identical(struck_block_johnson_cook(), 6, 30, "johnson_cook");
  EXPECT_GT(eroded.at_checkpoint, 0) << "no element eroded before the checkpoint";
  EXPECT_GT(eroded.at_end, eroded.at_checkpoint) << "no element eroded after the checkpoint";
}

TEST(CheckpointRestart, ACheckpointOfAnotherMeshIsRefusedNamingTheCounts) {
  const std::string path = temporary_checkpoint("other_mesh");
  Config config = struck_block();
  Solver saved(config);
  save(saved, path);
  config.mesh.z.cells += 1;
  Solver other(config);
  try {
    restore(other, path);
    ADD_FAILURE() << "restored a checkpoint of another mesh";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a checkpoint of another case"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace awj::fem
