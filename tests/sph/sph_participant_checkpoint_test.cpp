// Checkpoint and restart of sph_solver's adapter (SphParticipant::save_model,
// restore_model), driven as protocol::run_participant drives it: State,
// Advance (forces and support planes of a plate at z = 0), advance_to, and
// after window K the checkpoint. A second participant in the same output
// folder, configured from the same Welcome with its restart set and restored
// from that checkpoint, sends the same States from window K on, bit for bit,
// and leaves the same history, snapshot index, impacts and summary (but for
// the compute time, which is measured). Run at one thread: the walls'
// per-thread sums make the result depend on the thread count.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "protocol/case_file.hpp"
#include "sph_solver/adapter/sph_participant.hpp"

namespace awj::sph {
namespace {

constexpr double kWindow = 2e-7;      // s
constexpr int kWindows = 15;          // to 3 us; snapshots at 0, 1, 2 and 3 us
constexpr int kCheckpointWindow = 8;  // between two snapshots, after the column hit the plate
// m: the coupling forces act on particles this close to the plate, a little
// beyond the planes' reach, where the adapter takes a force for a contact.
constexpr double kForceReach = 4e-4;
constexpr double kForcePerMass = 1e6; // m/s^2

// A column with abrasive just above the plate and an inlet that goes on
// emitting above it, a no-slip side wall, removal of what splashes sideways.
const char* const kCase = R"(
title: "sph_checkpoint"
end_time: 3e-6
output_interval: 1e-6
sph {
  abrasive { }
  numerics { shifting: 1 smoothing_length: RATE ballistic_skip { velocity_tolerance: 1e-3 } }
  jet { tip { x: 0 y: 0 z: 2e-4 } direction { x: 0 y: 0 z: -1 } diameter: 0.6e-3 length: 0.6e-3 speed: 100
        spacing: 1e-4 abrasive_volume_fraction: 0.1 }
  inlet { centre { x: 0 y: 0 z: 1.2e-3 } direction { x: 0 y: 0 z: -1 } diameter: 0.6e-3 speed: 100 spacing: 1e-4
          water_mass_flow: 0.028 abrasive_mass_flow: 0.003 }
  wall { origin { x: 0.4e-3 y: -0.6e-3 z: -0.3e-3 } edge_u { x: 0 y: 0 z: 1.8e-3 } edge_v { x: 0 y: 1.2e-3 z: 0 }
         spacing: 0.8e-4 no_slip: true }
  region_of_interest { lo { x: -0.45e-3 y: -0.45e-3 z: -2e-4 } hi { x: 0.45e-3 y: 0.45e-3 z: 1.5e-3 } }
  gravity { x: 0 y: 0 z: -9.81 }
  gravity_ramp_time: 2e-6
}
)";

// As protocol::run_alone builds it.
wire::Welcome welcome() {
  const cases::Case c = protocol::parse_case(kCase, "sph_checkpoint");
  wire::Welcome w;
  w.set_protocol_version(protocol::kProtocolVersion);
  w.set_case_title(c.title());
  w.set_end_time(c.end_time());
  w.set_output_interval(c.output_interval());
  *w.mutable_particles_case() = c.sph();
  w.mutable_region()->set_unbounded(true);
  return w;
}

wire::Box everywhere() {
  wire::Box b;
  b.set_unbounded(true);
  return b;
}

// The coupler's answer to State s for window k (0-based, Advance.window k + 1):
// forces near the plate, varying with the window and the entry, and the
// plate's plane for every entry within the State's support reach.
wire::Advance advance_for(const wire::State& s, int k) {
  wire::Advance a;
  a.set_window(static_cast<std::uint64_t>(k + 1));
  a.set_window_start(k * kWindow);
  a.set_window_end((k + 1) * kWindow);
  *a.mutable_region() = everywhere();
  const wire::ParticleState& p = s.particles();
  for (int e = 0; e < p.id_size(); ++e) {
    const double x = p.position(3 * e), y = p.position(3 * e + 1), z = p.position(3 * e + 2);
    const double phase = 0.7 * k + 0.01 * static_cast<double>(p.id(e));
    const double f = z < kForceReach ? p.mass(e) * kForcePerMass : 0.0;
    a.add_force(f * std::sin(phase));
    a.add_force(f * std::cos(phase));
    a.add_force(f * std::sin(2 * phase));
    if (z < p.support_reach()) {
      a.add_support_particle(static_cast<std::uint32_t>(e));
      for (double v : {x, y, 0.0}) a.add_support_point(v);
      for (double v : {0.0, 0.0, 1.0}) a.add_support_normal(v);
      for (double v : {0.0, 0.0, 0.0}) a.add_support_velocity(v);
    }
  }
  return a;
}

// The State's bytes without its measured compute time.
std::string comparable(wire::State s) {
  s.set_compute_seconds(0);
  return s.SerializeAsString();
}

// Windows first..kWindows-1 as protocol::run_participant runs them, from the
// State at the first one's start; a checkpoint after window `checkpoint`
// (0: none). Returns every State sent.
std::vector<std::string> run_windows(SphParticipant& p, int first, int checkpoint) {
  std::vector<std::string> sent;
  wire::State s;
  p.write_state(s, everywhere());
  sent.push_back(comparable(s));
  for (int k = first; k < kWindows; ++k) {
    const wire::Advance a = advance_for(s, k);
    p.read_forces(a);
    p.advance_to(a.window_end());
    if (static_cast<int>(a.window()) == checkpoint) p.save_checkpoint(a.window(), a.window_end());
    s.Clear();
    p.write_state(s, everywhere());
    sent.push_back(comparable(s));
  }
  return sent;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The summary without the measured compute time.
std::string without_compute_time(const std::string& json) {
  std::istringstream in(json);
  std::string line, kept;
  while (std::getline(in, line))
    if (line.find("compute_seconds") == std::string::npos) kept += line + '\n';
  return kept;
}

// Rows of sph_impacts.csv whose time is at or after t.
int impacts_since(const std::string& csv, double t) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // the header
  int n = 0;
  while (std::getline(in, line)) n += std::stod(line.substr(0, line.find(','))) >= t;
  return n;
}

// The output files of a run, as text (the snapshots' data are in the history).
struct Outputs {
  std::string history, index, impacts, summary;
};

Outputs outputs(const std::filesystem::path& dir) {
  return {read_text(dir / "sph_history.csv"), read_text(dir / "sph.xdmf"), read_text(dir / "sph_impacts.csv"),
          without_compute_time(read_text(dir / "sph_summary.json"))};
}

// Runs the case uninterrupted with a checkpoint after window `checkpoint`,
// then restarts from it in the same folder and runs to the end again.
void expect_restart_after(int checkpoint, const std::string& name) {
  omp_set_num_threads(1);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const wire::Welcome w = welcome();
  const double t = checkpoint * kWindow;

  SphParticipant uninterrupted("sph", dir.string());
  uninterrupted.configure(w);
  const std::vector<std::string> sent = run_windows(uninterrupted, 0, checkpoint);
  const std::string summary = without_compute_time(uninterrupted.finish(true, "end time reached"));
  const Outputs expected = outputs(dir);
  ASSERT_TRUE(std::filesystem::exists(uninterrupted.checkpoint_path(checkpoint)));

  wire::Welcome restart = w;
  restart.mutable_restart()->set_window(static_cast<std::uint64_t>(checkpoint));
  restart.mutable_restart()->set_time(t);
  SphParticipant restarted("sph", dir.string());
  restarted.configure(restart);
  restarted.restore_checkpoint(static_cast<std::uint64_t>(checkpoint), t);
  const std::vector<std::string> resent = run_windows(restarted, checkpoint, 0);
  const std::string resummary = without_compute_time(restarted.finish(true, "end time reached"));
  const Outputs got = outputs(dir);

  ASSERT_EQ(resent.size(), sent.size() - static_cast<std::size_t>(checkpoint));
  for (std::size_t j = 0; j < resent.size(); ++j)
    EXPECT_TRUE(resent[j] == sent[static_cast<std::size_t>(checkpoint) + j]) << "the State after window " << checkpoint + j;
  EXPECT_EQ(resummary, summary);
  EXPECT_EQ(got.history, expected.history);
  EXPECT_EQ(got.index, expected.index);
  EXPECT_EQ(got.impacts, expected.impacts);
  EXPECT_EQ(got.summary, expected.summary);
  // The abrasive's first contacts come before and after the checkpoint.
  EXPECT_GT(impacts_since(expected.impacts, 0.0), impacts_since(expected.impacts, t));
  if (checkpoint < kWindows) {
    EXPECT_GT(impacts_since(expected.impacts, t), 0);
  }
  std::filesystem::remove_all(dir);
}

TEST(SphParticipantCheckpoint, ARestartSendsTheSameStatesAndLeavesTheSameFiles) {
  expect_restart_after(kCheckpointWindow, "sph_participant_checkpoint");
}

// Restarted after the last window, the run writes no snapshot more: the index
// it leaves must still be the whole run's, not one configure() began anew.
TEST(SphParticipantCheckpoint, ARestartAfterTheLastWindowLeavesTheWholeSnapshotIndex) {
  expect_restart_after(kWindows, "sph_participant_checkpoint_end");
}

}  // namespace
}  // namespace awj::sph
