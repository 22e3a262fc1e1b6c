// sph_solver: the jet as SPH particles.
//   sph_solver --connect ENDPOINT [--out DIR] [--name NAME]   coupled, the case comes from the coupler
//   sph_solver --case FILE [--out DIR]                         alone, for a case with only an sph part
#include "protocol/solver_main.hpp"
#include "sph_solver/adapter/sph_participant.hpp"

int main(int argc, char** argv) {
  return awj::protocol::solver_main(argc, argv, "sph_solver", [](const std::string& name, const std::string& out) {
    return std::make_unique<awj::sph::SphParticipant>(name, out);
  });
}
