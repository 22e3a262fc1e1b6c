#pragma once
// The energy account of the target (J), as the solver keeps it.
//
//   balance = KE + IE + HG + KE_er + IE_er + HG_er + E_abs - KE0 - IE0 - W_ext
//
// KE kinetic energy of the live nodes at the step end; IE internal energy,
// the stress work sum dt V sigma_mid : D of the live elements (strain energy
// plus plastic work); HG hourglass dissipation; *_er what eroded elements and
// detached nodes carried away when they left; E_abs the energy absorbed by
// the non-reflecting boundaries; KE0, IE0 at the first step; W_ext the work
// of the external (coupling) forces, the prescribed velocities and the rigid
// walls, each paired with the mid-step velocity v^{n+1/2} as central
// differences do (Belytschko, Liu & Moran 2000, Sec. 6.2.3: an energy
// balance of the explicit scheme checks |W_kin + W_int - W_ext| <= eps
// max(W_ext, W_int, W_kin)). A closed balance is zero up to the time
// discretisation error.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace awj::fem {

struct EnergyBalance {
  double kinetic = 0, internal = 0, hourglass = 0;
  double plastic_work = 0;  // part of internal + eroded_internal, not a term of its own
  double eroded_kinetic = 0, eroded_internal = 0, eroded_hourglass = 0;
  double boundary_absorbed = 0;
  double external_work = 0;
  double kinetic0 = 0, internal0 = 0;

  // Everything the body holds now or has given away (to erosion, to the boundary).
  double accounted() const {
    return kinetic + internal + hourglass + eroded_kinetic + eroded_internal + eroded_hourglass +
           boundary_absorbed;
  }
  double residual() const { return accounted() - kinetic0 - internal0 - external_work; }
  // residual / max(KE0 + IE0 + |W_ext|, accounted(), floor): relative to the
  // energy put in or, where work went out, to what is accounted now; zero
  // when no energy ever entered.
  double relative_error() const {
    const double scale = std::max({kinetic0 + internal0 + std::abs(external_work), accounted(),
                                   std::numeric_limits<double>::min()});
    return residual() / scale;
  }
  // Checkpoint and restart (state_visit.hpp).
  template <class Visitor>
  void visit_state(Visitor& v) {
    const std::pair<const char*, double*> terms[] = {
        {"kinetic", &kinetic}, {"internal", &internal}, {"hourglass", &hourglass}, {"plastic_work", &plastic_work},
        {"eroded_kinetic", &eroded_kinetic}, {"eroded_internal", &eroded_internal},
        {"eroded_hourglass", &eroded_hourglass}, {"boundary_absorbed", &boundary_absorbed},
        {"external_work", &external_work}, {"kinetic0", &kinetic0}, {"internal0", &internal0}};
    for (auto [key, value] : terms) v.scalar(key, *value);
  }
};

}  // namespace awj::fem
