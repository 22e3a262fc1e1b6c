#include "host_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "run_support.hpp"

namespace awj::system_test {

HostProcess::HostProcess(const std::string& ns, const std::string& program, int threads,
                         const std::vector<std::string>& args, const std::string& dir)
    : log_(dir + "/" + program + ".log") {
  // `ip netns exec` and `env` exec in place: the pid is the program's.
  std::vector<std::string> argv = {"ip", "netns", "exec", ns, "env", "OMP_NUM_THREADS=" + std::to_string(threads),
                                   "OMP_WAIT_POLICY=PASSIVE", std::string(AWJ_BIN_DIR) + "/" + program};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c_argv;
  for (auto& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("cannot fork for " + program);
  if (pid_ == 0) {
    const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::chdir(dir.c_str()) != 0) _exit(127);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execvp("ip", c_argv.data());
    _exit(127);
  }
}

HostProcess::~HostProcess() {
  if (exit_code_ || pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
}

std::optional<int> HostProcess::exit_code() {
  if (exit_code_) return exit_code_;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  return exit_code_;
}

std::optional<int> HostProcess::wait(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!exit_code() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return exit_code_;
}

std::string HostProcess::log() const { return read_text(log_); }

}  // namespace awj::system_test
