// Checkpoint and restart of the SPH solver (sph_solver/solver_state.hpp): a
// Solver saved after N coupling windows and restored into a fresh Solver of
// the same Config runs the next M windows bit for bit as the uninterrupted
// one. The scenes switch on what keeps state between steps: an inlet that
// goes on emitting (with the material lottery, or abrasive grains drawn from
// its random engine), removal outside the region of interest, the ballistic
// skip, particle shifting, XSPH and variable h, walls with their impulse and
// work, and a coupled surface whose planes and external forces change every
// window, set as the adapter sets them. Run at one thread: the walls'
// per-thread sums make the result depend on the thread count.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "protocol/output/checkpoint_archive.hpp"
#include "sph_solver/solver_state.hpp"

namespace awj::sph {
namespace {

namespace out = protocol::output;

constexpr double kSpacing = 1e-4;
// Finer than the fluid's, so that the fluid's varying h sets the neighbour grids' reach.
constexpr double kWallSpacing = 0.8e-4;
constexpr double kWindow = 2e-7;               // s, one coupling window (12 to 70 steps)
constexpr double kPlateSpeed = 0.5;            // m/s, the coupled plate moves down
constexpr double kForcePerMass = 1e6;          // m/s^2, amplitude of the coupling forces
constexpr double kForceReach = 3e-4;           // m, above the plate
constexpr int kWindowsBefore = 12;             // the column hits the plate in window 10
constexpr int kWindowsAfter = 6;

// A water column with abrasive just above a coupled plate at z = 0 (moving
// down), and an inlet above it that goes on emitting; particles splashing
// sideways leave the region of interest. Gravity ramps up over the run.
Config jet_on_plate() {
  Config c;
  c.materials.push_back(abrasive_material());
  c.numerics.ballistic_skip = true;
  c.numerics.ballistic_tolerance = 1e-3;
  c.numerics.shifting = 1.0;
  c.numerics.delta = 0.1;
  c.jets.push_back(JetColumn{Eigen::Vector3d(0, 0, 2e-4), -Eigen::Vector3d::UnitZ(), 0.6e-3, 0.6e-3, 100.0, kSpacing, 0.1});
  JetInlet inlet;
  inlet.centre = Eigen::Vector3d(0, 0, 1.2e-3);
  inlet.direction = -Eigen::Vector3d::UnitZ();
  inlet.diameter = 0.6e-3;
  inlet.speed = 100.0;
  inlet.spacing = kSpacing;
  inlet.water_mass_flow = 0.028;
  inlet.abrasive_mass_flow = 0.003;
  c.inlets.push_back(inlet);
  // A thin water jet beside it flies undisturbed: ballistic.
  inlet.centre = Eigen::Vector3d(-0.8e-3, 0, 1.2e-3);
  inlet.diameter = 0.3e-3;
  inlet.water_mass_flow = 0.007;
  inlet.abrasive_mass_flow = 0.0;
  c.inlets.push_back(inlet);
  c.region = RegionOfInterest{true, Eigen::Vector3d(-1.2e-3, -0.45e-3, -2e-4), Eigen::Vector3d(0.45e-3, 0.45e-3, 1.5e-3)};
  c.gravity = Eigen::Vector3d(0, 0, -9.81);
  c.gravity_ramp_time = 2e-6;
  c.seed = 5;
  return c;
}

// Abrasive SPH particles by the material lottery, a side wall at x = 0.4 mm
// (fluid on -x), XSPH and h integrated with the density.
Config with_wall_and_lottery() {
  Config c = jet_on_plate();
  c.numerics.xsph = 0.3;
  c.numerics.smoothing_length = Numerics::SmoothingLength::Rate;
  c.walls.push_back(Wall{Eigen::Vector3d(0.4e-3, -0.6e-3, -0.3e-3), Eigen::Vector3d(0, 0, 1.8e-3),
                         Eigen::Vector3d(0, 1.2e-3, 0), kWallSpacing, true});
  return c;
}

// The abrasive as grains (grains take no walls and no XSPH).
Config with_grains() {
  Config c = jet_on_plate();
  c.materials[kAbrasive].grain_diameter = 0.1e-3;
  return c;
}

// What the adapter does before window k: coupling forces on the particles
// near the plate (varying with the window and the particle; the jet above
// flies on undisturbed, and ballistic), and the plate's tangent plane for
// every particle within reach of it.
void couple(Solver& s, int k) {
  Particles& q = s.particles_mutable();
  s.clear_external_forces();
  const double plate = -kPlateSpeed * s.time();
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.z[i] - plate > kForceReach) continue;
    const double phase = 0.7 * k + 0.01 * static_cast<double>(q.id[i]);
    q.fx_ext[i] = q.mass[i] * kForcePerMass * std::sin(phase);
    q.fy_ext[i] = q.mass[i] * kForcePerMass * std::cos(phase);
    q.fz_ext[i] = q.mass[i] * kForcePerMass * std::sin(2 * phase);
  }
  std::vector<Solver::SurfacePlane> planes;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.z[i] - plate < 2 * q.h[i] + q.radius[i])
      planes.push_back({i, Eigen::Vector3d(q.x[i], q.y[i], plate), Eigen::Vector3d::UnitZ(),
                        Eigen::Vector3d(0, 0, -kPlateSpeed)});
  s.set_surface_planes(planes);
}

void run_windows(Solver& s, int first, int count) {
  for (int k = first; k < first + count; ++k) {
    couple(s, k);
    s.advance_to((k + 1) * kWindow);
  }
}

std::string scratch_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".h5")).string();
}

void save(Solver& s, const std::string& path) {
  out::CheckpointWriter archive(path);
  out::CheckpointSaver saver(archive);
  s.visit_state(saver);
  archive.commit();
}

void restore(Solver& s, const std::string& path) {
  const out::CheckpointReader archive(path);
  out::CheckpointLoader loader(archive);
  s.visit_state(loader);
}

template <class T>
::testing::AssertionResult same_bits(const char* what, const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << what << ": " << a.size() << " entries against " << b.size();
  if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0) {
    std::size_t i = 0;
    while (std::memcmp(&a[i], &b[i], sizeof(T)) == 0) ++i;
    return ::testing::AssertionFailure() << what << "[" << i << "]: " << +a[i] << " against " << +b[i];
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_bits(const char* what, double a, double b) {
  return same_bits(what, std::vector<double>{a}, std::vector<double>{b});
}

::testing::AssertionResult same_bits(const char* what, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return same_bits(what, std::vector<double>{a.x(), a.y(), a.z()}, std::vector<double>{b.x(), b.y(), b.z()});
}

void expect_same_particles(const Particles& a, const Particles& b) {
  EXPECT_TRUE(same_bits("id", a.id, b.id));
  EXPECT_TRUE(same_bits("material", a.material, b.material));
  EXPECT_TRUE(same_bits("surface_plane", a.surface_plane, b.surface_plane));
  const auto fields = [](const Particles& q) {
    return std::vector<std::pair<const char*, const std::vector<double>*>>{
        {"x", &q.x}, {"y", &q.y}, {"z", &q.z}, {"vx", &q.vx}, {"vy", &q.vy}, {"vz", &q.vz},
        {"ax", &q.ax}, {"ay", &q.ay}, {"az", &q.az}, {"fx_ext", &q.fx_ext}, {"fy_ext", &q.fy_ext},
        {"fz_ext", &q.fz_ext}, {"rho", &q.rho}, {"drho_dt", &q.drho_dt}, {"e", &q.e}, {"de_dt", &q.de_dt},
        {"p", &q.p}, {"c", &q.c}, {"mass", &q.mass}, {"h", &q.h}, {"h0", &q.h0}, {"radius", &q.radius}};
  };
  const auto fa = fields(a), fb = fields(b);
  for (std::size_t f = 0; f < fa.size(); ++f) EXPECT_TRUE(same_bits(fa[f].first, *fa[f].second, *fb[f].second));
}

void expect_same_flux(const Solver::Flux& a, const Solver::Flux& b) {
  EXPECT_EQ(a.count, b.count);
  EXPECT_TRUE(same_bits("flux mass", a.mass, b.mass));
  EXPECT_TRUE(same_bits("flux kinetic energy", a.kinetic_energy, b.kinetic_energy));
  EXPECT_TRUE(same_bits("flux internal energy", a.internal_energy, b.internal_energy));
  EXPECT_TRUE(same_bits("flux momentum", a.momentum, b.momentum));
}

void expect_same_solver(const Solver& a, const Solver& b) {
  EXPECT_TRUE(same_bits("time", a.time(), b.time()));
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.rate_evaluations(), b.rate_evaluations());
  EXPECT_EQ(a.ballistic_evaluations(), b.ballistic_evaluations());
  expect_same_particles(a.particles(), b.particles());
  expect_same_flux(a.emitted(), b.emitted());
  expect_same_flux(a.removed(), b.removed());
  for (std::size_t k = 0; k < a.config().walls.size(); ++k) {
    EXPECT_TRUE(same_bits("wall impulse", a.wall_impulse(k), b.wall_impulse(k)));
    EXPECT_TRUE(same_bits("wall work", a.wall_work(k), b.wall_work(k)));
    EXPECT_TRUE(same_bits("wall force", a.wall_force(k), b.wall_force(k)));
  }
  EXPECT_TRUE(same_bits("external work", a.external_work(), b.external_work()));
  EXPECT_TRUE(same_bits("gravity work", a.gravity_work(), b.gravity_work()));
  EXPECT_TRUE(same_bits("surface work", a.surface_work(), b.surface_work()));
  EXPECT_TRUE(same_bits("plane impulse x", a.surface_planes().jx, b.surface_planes().jx));
  EXPECT_TRUE(same_bits("plane impulse y", a.surface_planes().jy, b.surface_planes().jy));
  EXPECT_TRUE(same_bits("plane impulse z", a.surface_planes().jz, b.surface_planes().jz));
  EXPECT_TRUE(same_bits("stable dt", a.stable_dt(), b.stable_dt()));
  EXPECT_TRUE(same_bits("ballistic flags", a.ballistic(), b.ballistic()));
  for (std::size_t k = 0; k < a.inlets().size(); ++k) {
    EXPECT_EQ(a.inlets()[k].layers_emitted(), b.inlets()[k].layers_emitted());
    EXPECT_EQ(a.inlets()[k].grains_emitted(), b.inlets()[k].grains_emitted());
  }
}

std::size_t count_material(const Particles& q, std::uint8_t m) {
  std::size_t n = 0;
  for (std::uint8_t x : q.material) n += x == m;
  return n;
}

// Runs `config` uninterrupted and through a checkpoint, and checks that the
// window after the checkpoint exercises what the scene is for.
void expect_restart_is_bit_identical(const Config& config, const std::string& name) {
  omp_set_num_threads(1);
  const std::string path = scratch_path(name);
  Solver uninterrupted(config);
  run_windows(uninterrupted, 0, kWindowsBefore);
  save(uninterrupted, path);
  const long long emitted = uninterrupted.emitted().count, removed = uninterrupted.removed().count;
  const long long ballistic = uninterrupted.ballistic_evaluations();
  const std::size_t abrasive = count_material(uninterrupted.particles(), kAbrasive);
  run_windows(uninterrupted, kWindowsBefore, kWindowsAfter);

  Solver restarted(config);
  restore(restarted, path);
  std::filesystem::remove(path);
  run_windows(restarted, kWindowsBefore, kWindowsAfter);

  std::printf("%s: %zu particles, emitted %lld -> %lld, removed %lld -> %lld, ballistic %lld -> %lld, planes %zu\n",
              name.c_str(), uninterrupted.particles().size(), emitted, uninterrupted.emitted().count, removed,
              uninterrupted.removed().count, ballistic, uninterrupted.ballistic_evaluations(),
              uninterrupted.surface_planes().size());
  // The windows after the checkpoint emit, remove, skip, and push on the plate.
  EXPECT_GT(uninterrupted.emitted().count, emitted);
  EXPECT_GT(uninterrupted.removed().count, removed);
  EXPECT_GT(uninterrupted.ballistic_evaluations(), ballistic);
  EXPECT_GT(uninterrupted.surface_planes().size(), 0u);
  EXPECT_GT(count_material(uninterrupted.particles(), kAbrasive), abrasive);  // the inlet's lottery or grains
  expect_same_solver(uninterrupted, restarted);
}

TEST(SolverCheckpoint, ARestoredSolverWithWallsAndTheLotteryRunsOnBitForBit) {
  const Config config = with_wall_and_lottery();
  expect_restart_is_bit_identical(config, "sph_checkpoint_walls");
}

TEST(SolverCheckpoint, ARestoredSolverWithAbrasiveGrainsRunsOnBitForBit) {
  const Config config = with_grains();
  expect_restart_is_bit_identical(config, "sph_checkpoint_grains");
}

TEST(SolverCheckpoint, ACheckpointOfAnotherCaseIsRefused) {
  omp_set_num_threads(1);
  const std::string path = scratch_path("sph_checkpoint_other_case");
  Solver with_wall(with_wall_and_lottery());
  save(with_wall, path);
  Solver without_wall(with_grains());
  EXPECT_THROW(restore(without_wall, path), std::runtime_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace awj::sph
