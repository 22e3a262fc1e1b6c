#pragma once
// The adapter boundary: the case's sph section (Protobuf) -> sph::Config.
#include "protocol/case.pb.h"
#include "sph_solver/config.hpp"

namespace awj::sph {

/// Expects a section completed by the case reader (every default filled in).
Config config_from_case(const cases::SphCase& c);

}  // namespace awj::sph
