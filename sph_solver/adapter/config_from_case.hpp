#pragma once
// The adapter boundary: the case's sph section (Protobuf) -> sph::Config.
#include <string>
#include <vector>

#include "protocol/case.pb.h"
#include "sph_solver/config.hpp"
#include "sph_solver/jet_conditions.hpp"

namespace awj::sph {

/// Expects a section completed by the case reader (every default filled in).
/// A `cutting` block becomes a jet column or an inlet (jet_conditions.hpp);
/// if `report` is given, one line per derived quantity is appended to it.
Config config_from_case(const cases::SphCase& c, std::vector<std::string>* report = nullptr);

/// The cutting conditions of a `cutting` block (defaults filled in) and the
/// jet they give, for the run summary; `config` is config_from_case's result.
CuttingConditions cutting_inputs(const cases::CuttingConditions& c, const Config& config);

}  // namespace awj::sph
