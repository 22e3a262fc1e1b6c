#include "protocol/solver_participant.hpp"

#include <iostream>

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

}  // namespace awj::protocol
