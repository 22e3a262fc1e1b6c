#pragma once
// Run-time guards of the coupler (docs/stability.md): each window, what the
// participants sent and what the contact found is checked, and a run that can
// no longer be trusted is stopped with a message that says what went wrong,
// where (particle or node id, position, time) and which case field to change.
// A guard that trips returns that message; the server ends the run for all.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "coupler/contact/contact_result.hpp"
#include "coupler/contact/interface_data.hpp"
#include "coupler/coupling/energy_balance.hpp"

namespace awj::coupler {

struct GuardSettings {
  double energy_growth = 0.05;  // fraction of the energy brought (coupling.guard.energy_growth)
  bool warn_only = false;       // energy growth warns instead of stopping
  int particles_behind = 0;     // more than this in a window stops the run
  double step_collapse = 1e-3;  // a stable step below this fraction of its first stops the run
};

class RunGuards {
 public:
  explicit RunGuards(GuardSettings settings) : settings_(settings) {}

  /// The first particle or node with a position or velocity that is not finite.
  static std::optional<std::string> non_finite(const ParticleInterface& particles, double time);
  static std::optional<std::string> non_finite(const SurfaceInterface& surface, std::span<const std::int64_t> node_ids,
                                               double time);

  /// A participant's stable step below step_collapse times its first; the
  /// first call records the first steps. `name(i)` names participant i, and
  /// is called only for the message.
  std::optional<std::string> collapsed_step(const std::vector<double>& steps, double time,
                                            const std::function<std::string(std::size_t)>& name);

  /// More particles than allowed behind a face by more than their radius.
  std::optional<std::string> particles_behind(const ContactResult& contact, double time) const;

  /// Coupled energy grown past the bound (or not finite). With warn_only the
  /// message is returned once, as a warning, and `stop` says false.
  struct EnergyVerdict {
    std::string message;
    bool stop = false;
  };
  std::optional<EnergyVerdict> energy(const CoupledEnergyBalance& balance, double time);

  const GuardSettings& settings() const { return settings_; }

  /// Checkpoint and restart (protocol/output/checkpoint_archive.hpp).
  template <class Visitor>
  void visit_state(Visitor& v) {
    v.array("first_steps", first_steps_);
    v.scalar("warned_energy", warned_energy_);
  }

 private:
  GuardSettings settings_;
  std::vector<double> first_steps_;
  bool warned_energy_ = false;
};

}  // namespace awj::coupler
