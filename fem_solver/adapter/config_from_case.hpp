#pragma once
// The adapter boundary: the case's fem section (Protobuf) -> fem::Config.
#include "fem_solver/config.hpp"
#include "protocol/case.pb.h"

namespace awj::fem {

/// Expects a section completed by the case reader (every default filled in).
Config config_from_case(const cases::FemCase& c);

}  // namespace awj::fem
