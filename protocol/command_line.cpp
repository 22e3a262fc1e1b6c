#include "protocol/command_line.hpp"

#include <iostream>

namespace awj::protocol {

CommandLine::CommandLine(int argc, char** argv, std::string program, std::string usage,
                         std::set<std::string> with_value, std::set<std::string> flags) {
  auto refuse = [&](const std::string& why) {
    std::cerr << program << ": " << why << "\nusage: " << program << " " << usage << "\n";
    ok_ = false;
  };
  for (int i = 1; i < argc && ok_; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      refuse("help");
    } else if (with_value.count(a)) {
      if (i + 1 >= argc) {
        refuse("option " + a + " needs a value");
      } else {
        values_[a] = argv[++i];
      }
    } else if (flags.count(a)) {
      flags_set_.insert(a);
    } else {
      refuse("unknown argument '" + a + "'");
    }
  }
}

std::string CommandLine::value(const std::string& option, const std::string& fallback) const {
  auto it = values_.find(option);
  return it == values_.end() ? fallback : it->second;
}

}  // namespace awj::protocol
