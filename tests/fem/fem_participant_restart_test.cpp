// Checkpoint and restart of fem_solver's adapter (FemParticipant): a run
// driven as the coupler drives it (State, Advance with forces on the sent
// nodes, advance_to) that checkpoints after one window and goes on to the
// end, and a second participant in the same folder that configures from a
// restarting Welcome, restores that checkpoint and runs the same windows,
// leave the same history, crater profile, snapshot index and summary (but
// for the compute time) and send the same States. One thread (CTest sets
// OMP_NUM_THREADS=1): bit identity needs the reductions' order fixed.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "fem_solver/adapter/config_from_case.hpp"
#include "fem_solver/adapter/fem_participant.hpp"
#include "protocol/case_file.hpp"

namespace awj::fem {
namespace {

namespace fs = std::filesystem;

// A plastic block struck at the centre of its top face, eroding, with
// dashpots below, time levels and a depth probe (crater profile).
const char* const kCase = R"(
title: "fem checkpoint block"
end_time: 1e-6
output_interval: 1e-7
fem {
  mesh { x { min: -1e-3 max: 1e-3 cells: 8 focus: 0 size_ratio: 3 }
         y { min: -1e-3 max: 1e-3 cells: 8 focus: 0 size_ratio: 3 }
         z { min: -1e-3 max: 0 cells: 5 focus: 0 size_ratio: 3 } }
  plastic { yield_stress: 200e6 failure_strain: 0.08 }
  initial_velocity_region { region { lo { x: -0.3e-3 y: -0.3e-3 z: -1e-9 } hi { x: 0.3e-3 y: 0.3e-3 z: 1e-9 } }
                            velocity { x: 0 y: 0 z: -350 } }
  non_reflecting { region { lo { x: -1 y: -1 z: -1e-3 } hi { x: 1 y: 1 z: -1e-3 } } }
  penetration { entry { x: 0 y: 0 z: 0 } profile_half_width: 0.8e-3 profile_points: 9 }
  mixed_time_integration { }
}
)";

constexpr int kWindowsBefore = 6, kWindowsAfter = 30, kWindowsPerOutput = 4;

struct BlockRun {
  cases::Case c = protocol::parse_case(kCase, "checkpoint_block.textproto");
  double window = 2.6 * Solver(config_from_case(c.fem())).stable_dt();

  wire::Welcome welcome() const {
    wire::Welcome w;
    w.set_protocol_version(protocol::kProtocolVersion);
    w.set_case_title(c.title());
    w.set_end_time((kWindowsBefore + kWindowsAfter) * window);
    w.set_output_interval(kWindowsPerOutput * window);
    *w.mutable_surface_case() = c.fem();
    *w.mutable_region() = region();
    return w;
  }
  // The upper part of the block: the State sends only its faces' nodes.
  static wire::Box region() {
    wire::Box b;
    b.set_lo_x(-1), b.set_lo_y(-1), b.set_lo_z(-0.4e-3);
    b.set_hi_x(1), b.set_hi_y(1), b.set_hi_z(1);
    return b;
  }
};

// The coupling forces of window w on the nodes of the last State: down and
// sideways under a load at the centre of the top and one that traverses a
// coarse corner along x, changing every window.
wire::Advance advance_for(const wire::State& s, int w, double window) {
  wire::Advance a;
  a.set_window(w);
  a.set_window_start(w * window);
  a.set_window_end((w + 1) * window);
  *a.mutable_region() = BlockRun::region();
  const double phase = 2 * std::numbers::pi * w / 7.0;
  const double centre = -0.8e-3 + 0.3e-3 * w;
  const wire::SurfaceState& ss = s.surface();
  for (int k = 0; k < ss.node_id_size(); ++k) {
    const double x = ss.position(3 * k), y = ss.position(3 * k + 1), z = ss.position(3 * k + 2);
    const bool loaded = z > -0.1e-3 && (std::hypot(x, y) < 0.45e-3 || std::hypot(x - centre, y + 0.8e-3) < 0.45e-3);
    a.add_force(loaded ? 40.0 * std::sin(phase + x * 1e4) : 0.0);
    a.add_force(loaded ? 25.0 * std::cos(phase) : 0.0);
    a.add_force(loaded ? -300.0 * (1.0 + 0.5 * std::sin(phase)) : 0.0);
  }
  return a;
}

// Windows first .. first + count - 1 after the State `s`; returns the States
// sent after each (their compute time cleared: it is not the model's).
std::vector<wire::State> run_windows(FemParticipant& p, wire::State s, double window, int first, int count,
                                     bool checkpoint_after_first = false) {
  std::vector<wire::State> sent;
  for (int w = first; w < first + count; ++w) {
    p.read_forces(advance_for(s, w, window));
    p.advance_to((w + 1) * window);
    if (checkpoint_after_first && w == first) p.save_checkpoint(w, (w + 1) * window);
    s.Clear();
    p.write_state(s, BlockRun::region());
    s.set_compute_seconds(0);
    sent.push_back(s);
  }
  return sent;
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The summary without its compute time, which no two runs share.
std::string summary_without_compute_time(const fs::path& path) {
  std::istringstream in(text_of(path));
  std::string line, kept;
  while (std::getline(in, line))
    if (line.find("compute_seconds") == std::string::npos) kept += line + '\n';
  return kept;
}

struct Outputs {
  std::string history, profile, xdmf, summary;
};
Outputs outputs_in(const fs::path& dir) {
  return {text_of(dir / "fem_history.csv"), text_of(dir / "fem_crater_profile.csv"), text_of(dir / "fem.xdmf"),
          summary_without_compute_time(dir / "fem_summary.json")};
}

TEST(FemParticipantRestart, ARestartFromACheckpointLeavesTheUninterruptedRunsFilesAndStates) {
  const BlockRun run;
  const fs::path dir = fs::path(AWJ_TEST_OUT) / "fem_participant_restart";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::uint64_t checkpoint_window = kWindowsBefore - 1;
  const double checkpoint_time = kWindowsBefore * run.window;

  // Uninterrupted, writing a checkpoint after window kWindowsBefore - 1.
  FemParticipant first("fem", dir.string());
  first.configure(run.welcome());
  wire::State s0;
  first.write_state(s0, BlockRun::region());
  const std::vector<wire::State> before = run_windows(first, s0, run.window, 0, kWindowsBefore - 1);
  const std::vector<wire::State> checkpointed =
      run_windows(first, before.back(), run.window, kWindowsBefore - 1, 1, true);
  const std::vector<wire::State> after = run_windows(first, checkpointed.back(), run.window, kWindowsBefore, kWindowsAfter);
  first.finish(true, "end time reached");
  const Outputs uninterrupted = outputs_in(dir);
  ASSERT_TRUE(fs::exists(first.checkpoint_path(checkpoint_window)));

  // Restarted in the same folder, which holds the whole first run's files.
  FemParticipant second("fem", dir.string());
  wire::Welcome restart = run.welcome();
  restart.mutable_restart()->set_window(checkpoint_window);
  restart.mutable_restart()->set_time(checkpoint_time);
  second.configure(restart);
  second.restore_checkpoint(checkpoint_window, checkpoint_time);
  wire::State resumed;
  second.write_state(resumed, BlockRun::region());
  // The restarted coupler has no faces: the first State carries them again;
  // else it is the State the first run sent after the checkpoint.
  EXPECT_GT(resumed.surface().face_node_size(), 0);
  wire::State sent_then = checkpointed.back();
  resumed.mutable_surface()->clear_face_node();
  sent_then.mutable_surface()->clear_face_node();
  resumed.set_compute_seconds(0);
  EXPECT_EQ(resumed.SerializeAsString(), sent_then.SerializeAsString());
  const std::vector<wire::State> again = run_windows(second, resumed, run.window, kWindowsBefore, kWindowsAfter);
  second.finish(true, "end time reached");
  const Outputs restarted = outputs_in(dir);

  ASSERT_EQ(again.size(), after.size());
  for (std::size_t w = 0; w < after.size(); ++w)
    EXPECT_EQ(again[w].SerializeAsString(), after[w].SerializeAsString()) << "State after window " << kWindowsBefore + w;
  EXPECT_EQ(restarted.history, uninterrupted.history);
  EXPECT_EQ(restarted.profile, uninterrupted.profile);
  EXPECT_EQ(restarted.xdmf, uninterrupted.xdmf);
  EXPECT_EQ(restarted.summary, uninterrupted.summary);
  // The scene is what it claims: elements erode, and the faces change, on
  // both sides of the checkpoint.
  const auto revision = [](const wire::State& s) { return s.surface().face_revision(); };
  EXPECT_GT(revision(checkpointed.back()), revision(s0));
  EXPECT_GT(revision(after.back()), revision(checkpointed.back()));
}

}  // namespace
}  // namespace awj::fem
