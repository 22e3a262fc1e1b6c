#pragma once
// Running a Python participant (participants/*.py) in place of one of our
// solvers: run_coupled.sh starts the coupler and the other solver (--only),
// the Python participant joins by hand, as it would from another machine.
#include <string>

#include "run_support.hpp"

namespace awj::system_test {

struct PythonRun {
  Result coupled;           // run_coupled.sh: its exit code and output
  Result participant;       // the Python participant: its exit code and log
};

/// run_coupled.sh CASE --out OUT --bind tcp://127.0.0.1:PORT --only ONLY, and
/// at the same time Debian's python3 participants/SCRIPT --connect that
/// endpoint --out OUT ARGS (its log in OUT/SCRIPT.log).
PythonRun run_with_python_participant(const std::string& case_file, const std::string& out, int port,
                                      const std::string& only, const std::string& script,
                                      const std::string& args = "");

/// Debian's python3 on participants/SCRIPT ARGS, with the build's generated protocol code.
Result run_python(const std::string& script, const std::string& args);

}  // namespace awj::system_test
