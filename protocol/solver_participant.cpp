#include "protocol/solver_participant.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace awj::protocol {

void SolverParticipant::begin(const wire::Welcome& w) {
  case_title_ = w.case_title();
  output_interval_ = w.output_interval();
  next_output_ = output_interval_;
}

bool SolverParticipant::snapshot_due(double t) {
  if (t < next_output_ * (1 - 1e-12)) return false;
  while (next_output_ <= t * (1 + 1e-12)) next_output_ += output_interval_;
  return true;
}

void SolverParticipant::state_head(wire::State& s, double time, double stable_dt) const {
  s.set_time(time);
  s.set_stable_dt(stable_dt);
  s.set_substeps(last_substeps_);
  s.set_compute_seconds(last_compute_s_);
}

output::RunSummary SolverParticipant::summary_head(bool ok, const std::string& why) const {
  output::RunSummary s;
  s.set("program", program_);
  s.set("name", name_);
  s.set("case", case_title_);
  s.set("ok", ok);
  s.set("reason", why);
  s.set("compute_seconds", compute_s_);
  return s;
}

std::string SolverParticipant::publish(const output::RunSummary& s) const {
  s.write(out_dir_ + "/" + name_ + "_summary.json");
  const std::string text = s.to_string();
  std::cout << text << "\n";
  return text;
}

std::string SolverParticipant::checkpoint_path(std::uint64_t window) const {
  return out_dir_ + "/checkpoint/" + name_ + "_" + std::to_string(window) + ".h5";
}

namespace {

// This participant's checkpoints in dir, by window number.
std::vector<std::uint64_t> checkpoint_windows(const std::filesystem::path& dir, const std::string& name) {
  std::vector<std::uint64_t> windows;
  std::error_code ec;
  const std::string head = name + "_";
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() <= head.size() + 3 || file.rfind(head, 0) != 0 || !file.ends_with(".h5")) continue;
    const std::string_view digits(file.data() + head.size(), file.size() - head.size() - 3);
    if (digits.find_first_not_of("0123456789") != std::string_view::npos) continue;
    windows.push_back(std::stoull(std::string(digits)));
  }
  std::sort(windows.begin(), windows.end());
  return windows;
}

}  // namespace

void SolverParticipant::save_checkpoint(std::uint64_t window, double time) {
  const std::filesystem::path dir = std::filesystem::path(out_dir_) / "checkpoint";
  std::filesystem::create_directories(dir);
  output::CheckpointWriter archive(checkpoint_path(window));
  archive.put_text("participant.name", name_);
  archive.put_count("participant.window", static_cast<std::int64_t>(window));
  archive.put_value("participant.time", time);
  archive.put_value("participant.next_output", next_output_);
  archive.put_count("participant.last_substeps", last_substeps_);
  archive.put_value("participant.compute_seconds", compute_s_);
  save_model(archive);
  archive.commit();
  const std::vector<std::uint64_t> windows = checkpoint_windows(dir, name_);
  for (std::size_t i = 0; i + 2 < windows.size(); ++i) {
    std::error_code ignored;
    std::filesystem::remove(checkpoint_path(windows[i]), ignored);
  }
}

void SolverParticipant::restore_checkpoint(std::uint64_t window, double time) {
  const std::string path = checkpoint_path(window);
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("no checkpoint '" + path + "' for window " + std::to_string(window) +
                             " (restart with the --out folder this participant wrote into)");
  }
  const output::CheckpointReader archive(path);
  if (archive.text("participant.name") != name_ ||
      archive.count("participant.window") != static_cast<std::int64_t>(window) ||
      archive.value("participant.time") != time) {
    throw std::runtime_error("checkpoint '" + path + "' is of " + archive.text("participant.name") +
                             " after window " + std::to_string(archive.count("participant.window")) +
                             ", not of " + name_ + " after window " + std::to_string(window) +
                             " at t = " + std::to_string(time));
  }
  next_output_ = archive.value("participant.next_output");
  last_substeps_ = static_cast<int>(archive.count("participant.last_substeps"));
  compute_s_ = archive.value("participant.compute_seconds");
  restore_model(archive);
}

}  // namespace awj::protocol
