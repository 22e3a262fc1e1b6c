#pragma once
// The few command-line options of the three programs, parsed alike: unknown
// options and missing values are refused with the usage line (exit code 2).
#include <map>
#include <set>
#include <string>
#include <vector>

namespace awj::protocol {

class CommandLine {
 public:
  CommandLine(int argc, char** argv, std::string program, std::string usage, std::set<std::string> with_value,
              std::set<std::string> flags);
  bool ok() const { return ok_; }
  bool has(const std::string& option) const { return values_.count(option) > 0; }
  std::string value(const std::string& option, const std::string& fallback = "") const;
  bool flag(const std::string& option) const { return flags_set_.count(option) > 0; }

 private:
  bool ok_ = true;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_set_;
};

}  // namespace awj::protocol
