// coupler: runs the coupling of a case's participants over ZeroMQ.
//   coupler --case FILE [--bind ENDPOINT] [--out DIR] [--check] [--quiet]
#include <filesystem>
#include <iostream>

#include "coupler/server/coupling_server.hpp"
#include "protocol/case_file.hpp"
#include "protocol/command_line.hpp"

int main(int argc, char** argv) {
  using namespace awj;
  protocol::CommandLine cl(argc, argv, "coupler",
                           "--case FILE [--bind ENDPOINT] [--out DIR] [--check] [--quiet]",
                           {"--case", "--bind", "--out"}, {"--check", "--quiet"});
  if (!cl.ok()) return protocol::kExitBadInput;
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
  std::filesystem::create_directories(o.out_dir);
  return coupler::CouplingServer(std::move(c), o).run();
}
