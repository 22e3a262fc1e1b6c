#include "three_host_run.hpp"

#include <fstream>

#include "run_support.hpp"

namespace awj::system_test {

ThreeHostRun::ThreeHostRun(const std::string& name, const std::string& case_text, int port)
    : folder_of_coupler(fresh_out_dir(name + "/coupler")),
      folder_of_sph(fresh_out_dir(name + "/sph")),
      folder_of_fem(fresh_out_dir(name + "/fem")) {
  const std::string case_file = folder_of_coupler + "/case.textproto";
  std::ofstream(case_file) << case_text;
  const std::string p = std::string(":").append(std::to_string(port));
  sph_endpoint = "tcp://" + network.coupler_address(Host::sph) + p;
  fem_endpoint = "tcp://" + network.coupler_address(Host::fem) + p;
  coupler = std::make_unique<HostProcess>(
      network.name(Host::coupler), "coupler", kThreads.coupler,
      std::vector<std::string>{"--case", case_file, "--bind", "tcp://0.0.0.0" + p, "--out", folder_of_coupler, "--quiet"},
      folder_of_coupler);
  sph = std::make_unique<HostProcess>(network.name(Host::sph), "sph_solver", kThreads.sph,
                                      std::vector<std::string>{"--connect", sph_endpoint, "--out", folder_of_sph},
                                      folder_of_sph);
  fem = std::make_unique<HostProcess>(network.name(Host::fem), "fem_solver", kThreads.fem,
                                      std::vector<std::string>{"--connect", fem_endpoint, "--out", folder_of_fem},
                                      folder_of_fem);
}

}  // namespace awj::system_test
