#pragma once
// A refused case file: the message names file:line, the field, the value and
// what is allowed. Programs exit with code 2 on it.
#include <stdexcept>
#include <string>

namespace awj::protocol {

class CaseError : public std::runtime_error {
 public:
  explicit CaseError(const std::string& message) : std::runtime_error(message) {}
};

/// Exit code of every program for input it refuses.
inline constexpr int kExitBadInput = 2;

/// "file:line: field = value: problem. Allowed: ... " in one place so that all
/// messages read alike.
std::string format_case_error(const std::string& file, int line, const std::string& field,
                              const std::string& value, const std::string& problem);

}  // namespace awj::protocol
