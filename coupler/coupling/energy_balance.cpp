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
  return jet0_.kinetic + (jet_.supplied - jet0_.supplied) - jet_.kinetic;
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
