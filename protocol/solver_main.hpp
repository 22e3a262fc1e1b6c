#pragma once
// The whole main() of a solver program, written once: options, running a
// case alone (--case FILE) or joining a coupler (--connect ENDPOINT).
#include <functional>
#include <memory>
#include <string>

#include "protocol/participant_loop.hpp"

namespace awj::protocol {

using ParticipantFactory = std::function<std::unique_ptr<Participant>(const std::string& name, const std::string& out)>;

int solver_main(int argc, char** argv, const std::string& program, const ParticipantFactory& make);

/// Runs the participant without a coupler, on a case that has only its part.
int run_alone(Participant& p, const cases::Case& c);

}  // namespace awj::protocol
