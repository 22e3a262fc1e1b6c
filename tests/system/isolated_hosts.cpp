#include "isolated_hosts.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <regex>
#include <stdexcept>

#include "run_support.hpp"

namespace awj::system_test {
namespace {

const char* kPrefix = "awjnet";

const char* host_name(Host h) { return h == Host::coupler ? "coupler" : h == Host::sph ? "sph" : "fem"; }
int subnet(Host solver) { return solver == Host::sph ? 1 : 2; }

// Runs a shell command; throws with its output when it fails.
void shell(const std::string& command) {
  const Result r = run(command);
  if (r.exit_code != 0) throw std::runtime_error("'" + command + "' failed (exit " + std::to_string(r.exit_code) +
                                                 "): " + r.output);
}

// Namespaces left by a test process that was killed before its destructor
// ran (a ctest timeout): their owner's id is no longer alive.
void remove_orphans() {
  const std::string list = run("ip netns list").output;
  const std::regex re(std::string(kPrefix) + "([0-9]+)-[a-z]+");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), re); it != std::sregex_iterator(); ++it) {
    const pid_t owner = std::stoi((*it)[1].str());
    if (::kill(owner, 0) != 0 && errno == ESRCH) run("ip netns del " + it->str());
  }
}

}  // namespace

std::string IsolatedHosts::unavailable() {
  if (::geteuid() != 0) return "network namespaces need root (ip netns add); this test runs as uid " +
                               std::to_string(::geteuid());
  const std::string probe = std::string(kPrefix) + std::to_string(::getpid()) + "-probe";
  const Result r = run("ip netns add " + probe + " && ip netns del " + probe);
  if (r.exit_code != 0) return "'ip netns add' failed here: " + r.output;
  return "";
}

IsolatedHosts::IsolatedHosts() : prefix_(std::string(kPrefix) + std::to_string(::getpid()) + "-") {
  remove_orphans();
  try {
    for (Host h : {Host::coupler, Host::sph, Host::fem}) {
      shell("ip netns add " + name(h));
      shell("ip -n " + name(h) + " link set lo up");
    }
    for (Host s : {Host::sph, Host::fem}) {
      const std::string net = "10.200." + std::to_string(subnet(s)) + ".";
      const std::string end = std::string("to-") + host_name(s);  // the cable's end on the coupler's side
      shell("ip -n " + name(Host::coupler) + " link add " + end + " type veth peer name eth0 netns " + name(s));
      shell("ip -n " + name(Host::coupler) + " addr add " + net + "1/24 dev " + end);
      shell("ip -n " + name(s) + " addr add " + net + "2/24 dev eth0");
      shell("ip -n " + name(Host::coupler) + " link set " + end + " up");
      shell("ip -n " + name(s) + " link set eth0 up");
    }
  } catch (...) {
    remove();  // no half-built network left behind
    throw;
  }
}

IsolatedHosts::~IsolatedHosts() { remove(); }

void IsolatedHosts::remove() {
  // A veth pair goes with the namespace of either end.
  for (Host h : {Host::coupler, Host::sph, Host::fem}) run("ip netns del " + name(h));
}

std::string IsolatedHosts::name(Host h) const { return prefix_ + host_name(h); }

std::string IsolatedHosts::coupler_address(Host solver) const {
  return "10.200." + std::to_string(subnet(solver)) + ".1";
}

void IsolatedHosts::cut(Host solver) { shell("ip -n " + name(solver) + " link set eth0 down"); }

}  // namespace awj::system_test
