#include "python_participant.hpp"

#include <cstdio>
#include <sstream>

namespace awj::system_test {

namespace {
std::string python_command(const std::string& script, const std::string& args) {
  std::ostringstream c;
  c << "AWJ_PROTOCOL_PYTHON='" << AWJ_PROTOCOL_PYTHON << "' " << AWJ_PYTHON << ' '
    << source_path("participants/" + script) << ' ' << args;
  return c.str();
}
}  // namespace

Result run_python(const std::string& script, const std::string& args) { return run(python_command(script, args)); }

PythonRun run_with_python_participant(const std::string& case_file, const std::string& out, int port,
                                      const std::string& only, const std::string& script, const std::string& args) {
  const std::string endpoint = "tcp://127.0.0.1:" + std::to_string(port);
  const std::string log = out + "/" + script + ".log";
  // Both start at once; the participant waits for the coupler to bind
  // (ZMQ_IMMEDIATE, its join timeout), the coupler for it (join_timeout).
  // run() puts AWJ_BIN_DIR before the first command, run_coupled.sh.
  std::ostringstream command;
  command << source_path("run_coupled.sh") << ' ' << case_file << " --out " << out << " --bind " << endpoint
          << " --only " << only << " 2>&1 & coupled=$!; "
          << python_command(script, "--connect " + endpoint + " --out " + out + " " + args) << " >" << log
          << " 2>&1; participant=$?; wait $coupled; echo \"exit codes: $? $participant\"";
  const Result r = run(command.str());
  PythonRun p{{-1, r.output}, {-1, read_text(log)}};
  const auto at = r.output.rfind("exit codes: ");
  if (r.exit_code == 0 && at != std::string::npos &&
      std::sscanf(r.output.c_str() + at, "exit codes: %d %d", &p.coupled.exit_code, &p.participant.exit_code) == 2)
    return p;
  p.coupled.exit_code = p.participant.exit_code = -1;
  return p;
}

}  // namespace awj::system_test
