#pragma once
// One of our programs started on an isolated host (a network namespace,
// isolated_hosts.hpp): its own folder as working directory and output,
// nothing else of the test's. Killed at the end of the test if still running.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace awj::system_test {

class HostProcess {
 public:
  /// Runs AWJ_BIN_DIR/program with args in namespace `ns`, in folder `dir`,
  /// with OMP_NUM_THREADS=threads; stdout and stderr go to dir/program.log.
  HostProcess(const std::string& ns, const std::string& program, int threads, const std::vector<std::string>& args,
              const std::string& dir);
  ~HostProcess();
  HostProcess(const HostProcess&) = delete;
  HostProcess& operator=(const HostProcess&) = delete;

  /// The exit code (128 + signal when killed) once it has exited; nothing while it runs.
  std::optional<int> exit_code();
  /// Waits up to `seconds` for the exit code; nothing if it still runs then.
  std::optional<int> wait(double seconds);
  std::string log() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string log_;
};

}  // namespace awj::system_test
