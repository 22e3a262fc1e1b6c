#pragma once
// The few command-line options of the three programs, parsed alike:
// --help (or -h) prints the usage line, what the program does and every
// option with its default on stdout (exit 0); an unknown option, a missing
// value or a missing required option is refused on stderr with the usage
// line (exit code 2, kExitBadInput).
#include <map>
#include <set>
#include <string>
#include <vector>

namespace awj::protocol {

struct CommandOption {
  std::string name;      // "--case"
  std::string value;     // what follows it ("FILE"); empty for a flag
  std::string help;      // one line: what it does and its default
  bool required = false;
};

class CommandLine {
 public:
  CommandLine(int argc, char** argv, std::string program, std::string usage, std::string about,
              std::vector<CommandOption> options);
  // False when the program should stop at once, with exit_code().
  bool ok() const { return exit_code_ < 0; }
  int exit_code() const { return exit_code_ < 0 ? 0 : exit_code_; }
  bool has(const std::string& option) const { return values_.count(option) > 0; }
  std::string value(const std::string& option, const std::string& fallback = "") const;
  bool flag(const std::string& option) const { return flags_set_.count(option) > 0; }
  // Prints "program: why", then the usage line, on stderr; exit_code() becomes 2.
  void refuse(const std::string& why);

 private:
  std::string program_, usage_;
  int exit_code_ = -1;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_set_;
};

}  // namespace awj::protocol
