#pragma once
// A coupled case run as on three machines: the coupler and each solver on
// its own isolated host (isolated_hosts.hpp), each with its own folder. The
// coupler's folder gets the case; the solvers get only --connect and --out.
#include <memory>
#include <string>

#include "host_process.hpp"
#include "isolated_hosts.hpp"

namespace awj::system_test {

/// The threads of each program, the same in every run that is compared:
/// a reduction over other threads adds in another order.
struct Threads {
  int coupler = 2, sph = 2, fem = 1;
};
inline constexpr Threads kThreads;

class ThreeHostRun {
 public:
  /// Starts the run of `case_text` in fresh folders under the test output
  /// `name`/{coupler,sph,fem}; the coupler listens on `port` on every cable.
  ThreeHostRun(const std::string& name, const std::string& case_text, int port);

  IsolatedHosts network;  // declared first: the processes end before it goes
  std::string folder_of_coupler, folder_of_sph, folder_of_fem;
  std::string sph_endpoint, fem_endpoint;  // what each solver was told to --connect to
  std::unique_ptr<HostProcess> coupler, sph, fem;
};

}  // namespace awj::system_test
