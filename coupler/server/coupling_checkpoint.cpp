// Checkpoint and restart of the coupler (docs/protocol.md, "Checkpoint and
// restart"). After a window whose Advance asked for a checkpoint, every
// participant writes its own before it sends its State; once all the States
// are in, the coupler writes <out>/checkpoint/coupler.h5: the window it
// names is then complete on every side. A restart reads it back, welcomes
// the participants with that window, and goes on from their States.
#include <filesystem>
#include <stdexcept>

#include <google/protobuf/text_format.h>

#include "coupler/server/coupling_server.hpp"
#include "coupler/server/server_support.hpp"
#include "protocol/case_error.hpp"
#include "protocol/output/checkpoint_archive.hpp"

namespace awj::coupler {
namespace po = protocol::output;
namespace {

// The case a checkpoint belongs to, without what may change at a restart
// (when to write checkpoints, where to listen).
std::string case_fingerprint(cases::Case c) {
  c.mutable_coupling()->clear_checkpoint();
  c.mutable_coupling()->clear_endpoint();
  std::string text;
  google::protobuf::TextFormat::PrintToString(c, &text);
  return text;
}

std::vector<double> box_values(const wire::Box& b) {
  return {b.lo_x(), b.lo_y(), b.lo_z(), b.hi_x(), b.hi_y(), b.hi_z(), b.unbounded() ? 1.0 : 0.0};
}

wire::Box box_from(const std::vector<double>& v, const std::string& path) {
  if (v.size() != 7) throw std::runtime_error("checkpoint '" + path + "': a region of " + std::to_string(v.size()) + " values");
  wire::Box b;
  b.set_lo_x(v[0]);
  b.set_lo_y(v[1]);
  b.set_lo_z(v[2]);
  b.set_hi_x(v[3]);
  b.set_hi_y(v[4]);
  b.set_hi_z(v[5]);
  b.set_unbounded(v[6] != 0.0);
  return b;
}

// Warnings are lines of text; the separator never appears in them.
constexpr char kWarningSeparator = '\x1f';

}  // namespace

std::string CouplingServer::checkpoint_path() const { return options_.out_dir + "/checkpoint/coupler.h5"; }

bool CouplingServer::checkpoint_due(double window_end) const {
  if (!case_.coupling().has_checkpoint()) return false;
  if (window_end >= case_.end_time() * (1 - 1e-12)) return false;  // the run ends there anyway
  const auto& c = case_.coupling().checkpoint();
  if (c.every_windows() > 0 && (windows_ + 1) % static_cast<unsigned long long>(c.every_windows()) == 0) return true;
  return c.every_wall_seconds() > 0 && seconds_since(last_checkpoint_) >= c.every_wall_seconds();
}

// Every value of the coupler that one window carries to the next, for both
// directions (what is saved is what is restored).
template <class Visitor>
void CouplingServer::visit_state(Visitor& v) {
  v.scalar("time", time_);
  v.scalar("windows", windows_);
  auto contact = v.nested("contact");
  contact_.visit_state(contact);
  auto energy = v.nested("energy");
  energy_.visit_state(energy);
  auto guards = v.nested("guards");
  guards_.visit_state(guards);
  v.array("support_first", support_first_);
  v.array("support_node_id", support_node_id_);
  v.array("support_share", support_share_);
  v.scalar("support_impulse_lost", support_impulse_lost_);
  v.scalar("stiffness_time", stiffness_time_);
  v.scalar("region_margin", region_margin_);
  v.scalar("particles_behind_total", particles_behind_total_);
  v.scalar("next_flush", next_flush_);
  for (int i = 0; i < 3; ++i) v.scalar("impulse_" + std::to_string(i), impulse_[i]);
  v.scalar("contact_work", contact_work_);
  v.scalar("peak_normal_force", peak_normal_force_);
  // What the clock measured, so that the summary's totals cover both parts.
  v.scalar("contact_seconds", contact_seconds_);
  v.scalar("compute_seconds_particles", compute_seconds_[0]);
  v.scalar("compute_seconds_surface", compute_seconds_[1]);
  v.scalar("coupler_seconds", coupler_seconds_);
  v.scalar("loop_seconds", loop_seconds_);
}

void CouplingServer::save_checkpoint(std::uint64_t window) {
  std::filesystem::create_directories(options_.out_dir + "/checkpoint");
  po::CheckpointWriter archive(checkpoint_path());
  po::CheckpointSaver v(archive, "coupler.");
  v.text("case", case_fingerprint(case_));
  v.scalar("window", window);
  archive.put("coupler.region_particles", box_values(last_region_[0]));
  archive.put("coupler.region_surface", box_values(last_region_[1]));
  std::string warnings;
  for (const auto& w : warnings_) warnings += w + kWarningSeparator;
  v.text("warnings", warnings);
  v.scalar("wall_seconds", wall_before_restart_ + seconds_since(started_));
  visit_state(v);
  history_.save(archive, "history");
  archive.commit();
  last_checkpoint_ = Clock::now();
}

void CouplingServer::restore_checkpoint() {
  const std::string path = checkpoint_path();
  if (!std::filesystem::exists(path)) {
    throw protocol::CaseError("--restart: no checkpoint '" + path +
                              "'; restart with the --out folder of a run whose case has coupling.checkpoint, "
                              "after it wrote one");
  }
  const po::CheckpointReader archive(path);
  po::CheckpointLoader v(archive, "coupler.");
  std::string fingerprint;
  v.text("case", fingerprint);
  if (fingerprint != case_fingerprint(case_)) {
    throw protocol::CaseError("--restart: checkpoint '" + path + "' is of another case than '" + case_.title() +
                              "' as it reads now (only coupling.checkpoint and coupling.endpoint may change at a "
                              "restart); restart with the case file the run started with");
  }
  v.scalar("window", restart_window_);
  last_region_[0] = box_from(archive.doubles("coupler.region_particles"), path);
  last_region_[1] = box_from(archive.doubles("coupler.region_surface"), path);
  std::string warnings;
  v.text("warnings", warnings);
  warnings_.clear();
  for (std::size_t start = 0, end; (end = warnings.find(kWarningSeparator, start)) != std::string::npos; start = end + 1)
    warnings_.push_back(warnings.substr(start, end - start));
  v.scalar("wall_seconds", wall_before_restart_);
  visit_state(v);
  history_.restore(archive, "history");
}

}  // namespace awj::coupler
