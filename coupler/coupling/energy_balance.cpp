#include "coupler/coupling/energy_balance.hpp"

#include <cmath>

namespace awj::coupler {

void CoupledEnergyBalance::record(const EnergyAccount& jet, const EnergyAccount& target) {
  if (!started_) {
    jet0_ = jet;
    target0_ = target;
    started_ = true;
  }
  jet_ = jet;
  target_ = target;
}

double CoupledEnergyBalance::jet_kinetic_energy_lost() const {
  // Removed material counts as kept: it left the region, it was not lost to
  // the target (dissipated holds its kinetic and internal energy).
  return jet0_.kinetic + jet_.supplied - jet_.kinetic - (jet_.dissipated - jet0_.dissipated);
}

double CoupledEnergyBalance::residual() const {
  auto own_error = [](const EnergyAccount& now, const EnergyAccount& start) {
    return now.held() - start.held() - (now.supplied - start.supplied) - (now.coupling_work - start.coupling_work) -
           (now.other_work - start.other_work);
  };
  return own_error(jet_, jet0_) + own_error(target_, target0_);
}

double CoupledEnergyBalance::relative_error() const {
  const double lost = jet_kinetic_energy_lost();
  return lost > 0 ? residual() / lost : 0.0;
}

}  // namespace awj::coupler
