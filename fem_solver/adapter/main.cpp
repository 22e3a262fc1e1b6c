// fem_solver: the target as explicit-dynamics hexahedra.
//   fem_solver --connect ENDPOINT [--out DIR] [--name NAME]   coupled, the case comes from the coupler
//   fem_solver --case FILE [--out DIR]                         alone, for a case with only an fem part
#include "protocol/solver_main.hpp"
#include "fem_solver/adapter/fem_participant.hpp"

int main(int argc, char** argv) {
  return awj::protocol::solver_main(argc, argv, "fem_solver", [](const std::string& name, const std::string& out) {
    return std::make_unique<awj::fem::FemParticipant>(name, out);
  });
}
