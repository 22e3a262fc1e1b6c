#pragma once
#include <utility>
// The coupled energy balance of the jet and the target, from the energy
// accounts the two participants report each window (protocol EnergyAccount).
//
// Each participant keeps E = kinetic + internal + dissipated, and
//   E - E(first State) = supplied + coupling_work + other_work + its own error.
// The work the coupler's forces did on both sides together is minus the
// energy the contact interface took, the contact ("sliding interface")
// energy of LS-DYNA's glstat:
//   contact = -(coupling_work_jet + coupling_work_target),
// positive when the interface stores or dissipates energy; a negative
// contact energy means the contact scheme created energy. The balance
//   jet energy lost = target energy gained + contact energy
// then holds up to the residual, the sum of the participants' own errors:
//   residual = sum over both of (E - E0 - supplied - coupling_work - other_work).
// The energy the two hold together grew, beyond what was supplied and what
// other forces did, by
//   growth = residual - contact,
// which is energy created (by the contact or by either solver) when > 0.
// Both are reported against a scale that is never zero while anything moves:
// the kinetic energy both sides started with plus all that was supplied since.

namespace awj::coupler {

struct EnergyAccount {
  double kinetic = 0, internal = 0, dissipated = 0, supplied = 0, coupling_work = 0, other_work = 0;
  double held() const { return kinetic + internal + dissipated; }
};

class CoupledEnergyBalance {
 public:
  /// The accounts at the end of a window; the first call sets the start.
  void record(const EnergyAccount& jet, const EnergyAccount& target);
  bool started() const { return started_; }

  /// K0 + supplied - K: the kinetic energy the jet no longer has, given to
  /// the target and the interface, turned into its own heat, or carried out
  /// of its region by removed particles (part of `dissipated`).
  double jet_kinetic_energy_lost() const;
  /// Change of the jet's internal energy (compression and viscous heat).
  double jet_internal_energy_gained() const { return jet_.internal - jet0_.internal; }
  /// Change of kinetic + internal + dissipated of the target, less its other work.
  double target_energy_gained() const { return target_.held() - target0_.held() - target_.other_work; }
  double contact_energy() const { return -(jet_.coupling_work + target_.coupling_work); }
  double residual() const;
  /// K0 (jet and target) + supplied since the start: what the run brought, J.
  double energy_scale() const;
  /// residual / energy_scale(), signed (0 only when nothing moves).
  double relative_error() const;
  /// residual - contact_energy: energy created when > 0, J.
  double energy_growth() const { return residual() - contact_energy(); }
  /// energy_growth() / energy_scale(), signed.
  double relative_growth() const;

  const EnergyAccount& jet() const { return jet_; }
  const EnergyAccount& target() const { return target_; }

  /// Checkpoint and restart (protocol/output/checkpoint_archive.hpp).
  template <class Visitor>
  void visit_state(Visitor& v) {
    v.scalar("started", started_);
    const std::pair<const char*, EnergyAccount*> accounts[] = {
        {"jet0", &jet0_}, {"target0", &target0_}, {"jet", &jet_}, {"target", &target_}};
    for (const auto& [name, a] : accounts) {
      auto n = v.nested(name);
      n.scalar("kinetic", a->kinetic);
      n.scalar("internal", a->internal);
      n.scalar("dissipated", a->dissipated);
      n.scalar("supplied", a->supplied);
      n.scalar("coupling_work", a->coupling_work);
      n.scalar("other_work", a->other_work);
    }
  }

 private:
  bool started_ = false;
  EnergyAccount jet0_, target0_, jet_, target_;
};

}  // namespace awj::coupler
