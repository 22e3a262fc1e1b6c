#include "protocol/command_line.hpp"

#include <algorithm>
#include <iostream>

#include "protocol/case_error.hpp"

namespace awj::protocol {

CommandLine::CommandLine(int argc, char** argv, std::string program, std::string usage, std::string about,
                         std::vector<CommandOption> options)
    : program_(std::move(program)), usage_(std::move(usage)) {
  auto find = [&](const std::string& name) {
    return std::find_if(options.begin(), options.end(), [&](const CommandOption& o) { return o.name == name; });
  };
  for (int i = 1; i < argc && ok(); ++i) {
    const std::string a = argv[i];
    const auto option = find(a);
    if (a == "--help" || a == "-h") {
      std::cout << "usage: " << program_ << " " << usage_ << "\n" << about << "\n\noptions:\n";
      std::size_t width = 10;  // "-h, --help"
      for (const CommandOption& o : options) width = std::max(width, o.name.size() + 1 + o.value.size());
      for (const CommandOption& o : options) {
        const std::string left = o.value.empty() ? o.name : o.name + " " + o.value;
        std::cout << "  " << left << std::string(width + 2 - left.size(), ' ') << o.help << "\n";
      }
      std::cout << "  -h, --help" << std::string(width - 8, ' ') << "this help\n";
      exit_code_ = 0;
    } else if (option == options.end()) {
      refuse("unknown argument '" + a + "'");
    } else if (option->value.empty()) {
      flags_set_.insert(a);
    } else if (i + 1 >= argc) {
      refuse("option " + a + " needs a value (" + option->value + ")");
    } else {
      values_[a] = argv[++i];
    }
  }
  for (const CommandOption& o : options)
    if (ok() && o.required && !has(o.name)) refuse("missing " + o.name + " " + o.value);
}

void CommandLine::refuse(const std::string& why) {
  std::cerr << program_ << ": " << why << "\nusage: " << program_ << " " << usage_ << " (--help lists every option)\n";
  exit_code_ = kExitBadInput;
}

std::string CommandLine::value(const std::string& option, const std::string& fallback) const {
  auto it = values_.find(option);
  return it == values_.end() ? fallback : it->second;
}

}  // namespace awj::protocol
