// coupler: runs the coupling of a case's participants over ZeroMQ.
//   coupler --case FILE [--bind ENDPOINT] [--out DIR] [--check] [--quiet] [--restart]
#include <filesystem>
#include <iostream>

#include "coupler/server/coupling_server.hpp"
#include "protocol/case_file.hpp"
#include "protocol/command_line.hpp"

int main(int argc, char** argv) {
  using namespace awj;
  protocol::CommandLine cl(
      argc, argv, "coupler", "--case FILE [--bind ENDPOINT] [--out DIR] [--check] [--quiet] [--restart]",
      "Runs the coupling of a case's participants over ZeroMQ: waits for them to join, then exchanges\n"
      "their interface states and forces window by window (docs/protocol.md). ./run_coupled.sh starts it\n"
      "with the solvers.",
      {{"--case", "FILE", "the case (textproto, docs/cases.md); required", true},
       {"--bind", "ENDPOINT", "where to listen, e.g. tcp://0.0.0.0:5555; default the case's coupling.endpoint"},
       {"--out", "DIR", "output folder (coupler.log, coupler_history.csv, coupler_summary.json); default ."},
       {"--check", "", "check the case and print what it runs (coupled, sph or fem), then exit: 0 accepted, 2 refused"},
       {"--quiet", "", "no progress line on stderr"},
       {"--restart", "", "continue the run whose output is in --out from its last checkpoint (coupling.checkpoint; "
                         "docs/protocol.md, \"Checkpoint and restart\")"}});
  if (!cl.ok()) return cl.exit_code();
  cases::Case c;
  try {
    c = protocol::load_case(cl.value("--case"));
  } catch (const protocol::CaseError& e) {
    std::cerr << "coupler: refused case: " << e.what() << "\n";
    return protocol::kExitBadInput;
  }
  if (cl.flag("--check")) {
    std::cout << (protocol::is_coupled(c) ? "coupled" : c.has_sph() ? "sph" : "fem") << "\n";
    return 0;
  }
  coupler::ServerOptions o;
  o.endpoint = cl.value("--bind");
  o.out_dir = cl.value("--out", ".");
  o.quiet = cl.flag("--quiet");
  o.restart = cl.flag("--restart");
  std::filesystem::create_directories(o.out_dir);
  return coupler::CouplingServer(std::move(c), o).run();
}
