#include "protocol/case_error.hpp"

namespace awj::protocol {

std::string format_case_error(const std::string& file, int line, const std::string& field,
                              const std::string& value, const std::string& problem) {
  std::string out = file + ":" + std::to_string(line) + ": " + field;
  if (!value.empty()) out += " = " + value;
  out += ": " + problem;
  return out;
}

}  // namespace awj::protocol
