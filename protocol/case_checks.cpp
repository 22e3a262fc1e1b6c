#include "protocol/case_checks.hpp"

#include <algorithm>

#include "protocol/case_checker.hpp"
#include "protocol/case_limits.hpp"

namespace awj::protocol {

// What a coupled jet needs that the SPH part alone does not: artificial
// viscosity of at least 0.1. Below it, the water's first layer on the
// contact is left undamped and disordered, and the steady force on
// jet_on_plate is 7.4 % over rho A v^2 at alpha = 0.01. Particle shifting
// (at least 1) with the surface support keeps it ordered: alpha 0.05 is then
// allowed (docs/stability.md).
void check_coupled_jet(const Checker& k, const Scope& top) {
  const cases::Case& c = *dynamic_cast<const cases::Case*>(top.msg);
  Scope sph = k.child(top, "sph", false);
  Scope numerics = k.child(sph, "numerics", false);
  const double alpha = c.sph().numerics().alpha();
  const bool ordered = c.coupling().contact().surface_support() && c.sph().numerics().shifting() >= kMinShiftingForLowAlpha;
  const double floor = ordered ? kMinCoupledAlphaShifted : kMinCoupledAlpha;
  if (alpha < floor) {
    // The fields that lower the floor, with their lines where the case sets
    // them: a changed one is named where it was changed.
    Scope contact = k.child(k.child(top, "coupling", false), "contact", false);
    auto at = [&](const Scope& s, const char* field) {
      return k.has(s, field) ? ", line " + std::to_string(k.line_of(s, field)) : std::string();
    };
    k.fail(k.has(numerics, "alpha") ? k.line_of(numerics, "alpha") : numerics.line, k.dotted(numerics, "alpha"),
           show(alpha),
           "out of range for a jet on a target: it must be at least " + show(floor) +
               (ordered ? "" : " (0.05 with coupling.contact.surface_support" + at(contact, "surface_support") +
                                   "; and sph.numerics.shifting >= 1" + at(numerics, "shifting") + ")") +
               "; below, the water's first layer on the contact is left undamped and the steady force is 3.5 to "
               "7.4 % too high at 0.01 (docs/stability.md)");
  }
}

// With the surface support the images hold a sheet only where it is resolved:
// each jet needs kMinSupportedParticlesAcross particles across its diameter.
void check_supported_resolution(const Checker& k, const Scope& top) {
  Scope sph = k.child(top, "sph", false);
  auto across = [&](const Scope& s, double diameter, const char* what) {
    const double dp = s.msg->GetReflection()->GetDouble(*s.msg, k.field(s, "spacing"));
    if (diameter / dp >= kMinSupportedParticlesAcross) return;
    k.fail(k.line_of(s, "spacing"), k.dotted(s, "spacing"), show(dp),
           "too coarse for coupling.contact.surface_support: the jet needs at least " +
               show(kMinSupportedParticlesAcross) + " particles across its " + what + " " + show(diameter) +
               " m, and has " + show(diameter / dp) + ": make the spacing at most " +
               show(diameter / kMinSupportedParticlesAcross) +
               " m or leave the surface support off (jet_on_plate's steady force was +5.5 % at 5 across, +2.4 % at 8; "
               "docs/stability.md)");
  };
  const auto& part = static_cast<const cases::SphCase&>(*sph.msg);
  for (int i = 0; i < part.jet_size(); ++i) across(k.element(sph, "jet", i), part.jet(i).diameter(), "diameter");
  for (int i = 0; i < part.inlet_size(); ++i)
    if (part.inlet(i).has_diameter()) across(k.element(sph, "inlet", i), part.inlet(i).diameter(), "diameter");
  if (part.has_cutting())
    across(k.child(sph, "cutting", false), part.cutting().mixing_tube_diameter(), "mixing tube diameter");
}

// The top level: times, which parts, then each part.
void check_and_complete(cases::Case& c, const google::protobuf::TextFormat::ParseInfoTree& tree,
                        const std::string& file) {
  Checker k(file);
  Scope top{&c, &tree, "", 1};
  check_strings_are_utf8(k, top);
  const double end = k.number(top, "end_time", positive("s").physical(kMinEndTime, kMaxTime,
                                                                     "from a nanosecond to the 10 s no scene here needs"));
  const double interval =
      k.number(top, "output_interval", positive("s").physical(0, kMaxTime, "no run is longer than 10 s"), end / 20);
  if (!(end / interval <= kMaxSnapshots)) {
    k.fail(k.line_of(top, "output_interval"), "output_interval", show(interval),
           "out of range: end_time / output_interval = " + show(end / interval) + " snapshots, more than the " +
               show(kMaxSnapshots) + " that fill any disk before the end: make it at least " +
               show(end / kMaxSnapshots) + " s");
  }
  if (!c.has_sph() && !c.has_fem()) {
    k.fail(1, "sph, fem", "", "missing: a case needs an 'sph { ... }' part, an 'fem { ... }' part, or both");
  }
  if (c.has_sph()) check_sph(k, k.child(top, "sph", false));
  if (c.has_fem()) check_fem(k, k.child(top, "fem", false));
  check_coupling(k, k.child(top, "coupling", false));
  if (c.has_sph() && c.has_fem()) check_coupled_jet(k, top);
  if (c.has_sph() && c.has_fem() && c.coupling().contact().surface_support()) check_supported_resolution(k, top);
  if (!c.has_title()) {
    // The file name stands for the title; the wire carries only UTF-8.
    std::string title = file;
    if (!is_utf8(title)) std::replace_if(title.begin(), title.end(), [](char ch) { return ch & 0x80; }, '?');
    c.set_title(title);
  }
  check_numbers_are_finite(k, top);
  check_estimate(k, top);
}

}  // namespace awj::protocol
