#pragma once
// Three "hosts" on one machine: a Linux network namespace each for the
// coupler, the SPH solver and the FEM solver, each solver cabled to the
// coupler by its own veth pair (10.200.1.0/24 and 10.200.2.0/24). A process
// in one namespace reaches another only through those cables, as on separate
// machines. The namespaces carry this process's id, so parallel test runs do
// not collide; the destructor deletes them, and with them the cables.
#include <string>

namespace awj::system_test {

enum class Host { coupler, sph, fem };

class IsolatedHosts {
 public:
  /// Why namespaces cannot be made here ("" when they can): not root, or
  /// `ip netns add` failed.
  static std::string unavailable();

  /// Builds the namespaces and cables; throws naming the command that failed.
  IsolatedHosts();
  ~IsolatedHosts();
  IsolatedHosts(const IsolatedHosts&) = delete;
  IsolatedHosts& operator=(const IsolatedHosts&) = delete;

  /// The namespace's name, for `ip netns exec`.
  std::string name(Host h) const;
  /// The coupler's address on the solver's cable, e.g. 10.200.1.1.
  std::string coupler_address(Host solver) const;
  /// Pulls the solver's cable: its interface goes down, nothing passes.
  void cut(Host solver);

 private:
  void remove();
  std::string prefix_;
};

}  // namespace awj::system_test
