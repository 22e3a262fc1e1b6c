#pragma once
// What both solvers' adapters share on top of protocol::Participant: the case
// title and output schedule from the Welcome, the timing of each window, the
// common head of a State, and the run summary's common part.
#include <chrono>
#include <cstdint>
#include <string>

#include "protocol/output/checkpoint_archive.hpp"
#include "protocol/output/run_summary.hpp"
#include "protocol/participant_loop.hpp"

namespace awj::protocol {

class SolverParticipant : public Participant {
 public:
  SolverParticipant(std::string name, std::string program, std::string out_dir)
      : name_(std::move(name)), program_(std::move(program)), out_dir_(std::move(out_dir)) {}
  std::string name() const override { return name_; }
  /// <out>/checkpoint/<name>_<window>.h5: this class's own values (output
  /// schedule, last window's step count, compute time) and then save_model's.
  /// Keeps the newest two of this participant's checkpoints: the coupler's
  /// own checkpoint, written once every participant's State of that window
  /// is in, may still name the older one when a run is killed.
  void save_checkpoint(std::uint64_t window, double time) final;
  void restore_checkpoint(std::uint64_t window, double time) final;
  std::string checkpoint_path(std::uint64_t window) const;

 protected:
  /// Takes the case title and output interval of the run.
  void begin(const wire::Welcome& w);
  /// Runs `advance` (which returns its step count) and times it.
  template <class Advance>
  int timed(Advance&& advance) {
    const auto t0 = std::chrono::steady_clock::now();
    last_substeps_ = advance();
    last_compute_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    compute_s_ += last_compute_s_;
    return last_substeps_;
  }
  /// True once per output interval: at the first window end at or after each multiple.
  bool snapshot_due(double t);
  /// time, stable step, and the last window's substeps and compute time.
  void state_head(wire::State& s, double time, double stable_dt) const;
  /// program, name, case, ok, reason, compute time.
  output::RunSummary summary_head(bool ok, const std::string& why) const;
  /// Writes <out>/<name>_summary.json, prints it, returns its text.
  std::string publish(const output::RunSummary& s) const;

  const std::string& out_dir() const { return out_dir_; }

  /// Every value of the model and its output that the next window reads, bit
  /// for bit (restore_model gets a model freshly configured from the same case).
  virtual void save_model(output::CheckpointWriter& archive) const = 0;
  virtual void restore_model(const output::CheckpointReader& archive) = 0;

 private:
  std::string name_, program_, out_dir_, case_title_;
  double output_interval_ = 0, next_output_ = 0;
  int last_substeps_ = 0;
  double last_compute_s_ = 0, compute_s_ = 0;
};

}  // namespace awj::protocol
