// The programs' command lines (protocol/command_line.hpp): --help lists every
// option on stdout and exits 0; what is wrong is refused on stderr with the
// usage line and exit code 2.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocol/case_error.hpp"
#include "protocol/command_line.hpp"

namespace awj::protocol {
namespace {

const std::vector<CommandOption> kOptions{{"--case", "FILE", "the case; required", true},
                                          {"--out", "DIR", "output folder; default ."},
                                          {"--quiet", "", "no progress line"}};

struct Parsed {
  bool ok;
  int exit_code;
  std::string out, err, out_dir;
  bool quiet;
};

Parsed parse(std::vector<std::string> args) {
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  CommandLine cl(static_cast<int>(argv.size()), argv.data(), "prog", "--case FILE [--out DIR] [--quiet]",
                 "Does one thing.", kOptions);
  Parsed p{cl.ok(), cl.exit_code(), "", "", cl.value("--out", "."), cl.flag("--quiet")};
  p.out = testing::internal::GetCapturedStdout();
  p.err = testing::internal::GetCapturedStderr();
  return p;
}

TEST(CommandLine, HelpListsEveryOptionOnStdoutAndExitsZero) {
  for (const char* help : {"--help", "-h"}) {
    const Parsed p = parse({help});
    EXPECT_FALSE(p.ok);
    EXPECT_EQ(p.exit_code, 0);
    EXPECT_EQ(p.err, "");
    EXPECT_NE(p.out.find("usage: prog --case FILE [--out DIR] [--quiet]"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("Does one thing."), std::string::npos) << p.out;
    for (const CommandOption& o : kOptions) {
      EXPECT_NE(p.out.find(o.name), std::string::npos) << o.name << "\n" << p.out;
      EXPECT_NE(p.out.find(o.help), std::string::npos) << o.help << "\n" << p.out;
    }
    EXPECT_NE(p.out.find("-h, --help"), std::string::npos) << p.out;
  }
}

TEST(CommandLine, ValuesAndFlagsAreRead) {
  const Parsed p = parse({"--case", "a.textproto", "--out", "dir", "--quiet"});
  EXPECT_TRUE(p.ok);
  EXPECT_EQ(p.out_dir, "dir");
  EXPECT_TRUE(p.quiet);
}

TEST(CommandLine, WhatIsWrongIsRefusedWithTheUsageLineAndExitCodeTwo) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> wrong{
      {{}, "prog: missing --case FILE"},
      {{"--case"}, "prog: option --case needs a value (FILE)"},
      {{"--case", "a", "--bogus"}, "prog: unknown argument '--bogus'"},
      {{"--case", "a", "extra"}, "prog: unknown argument 'extra'"}};
  for (const auto& [args, why] : wrong) {
    const Parsed p = parse(args);
    EXPECT_FALSE(p.ok);
    EXPECT_EQ(p.exit_code, kExitBadInput);
    EXPECT_EQ(p.out, "");
    EXPECT_NE(p.err.find(why), std::string::npos) << p.err;
    EXPECT_NE(p.err.find("usage: prog --case FILE"), std::string::npos) << p.err;
  }
}

}  // namespace
}  // namespace awj::protocol
