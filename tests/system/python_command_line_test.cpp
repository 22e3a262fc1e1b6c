// The Python participants' command line is the C++ solvers': --help exits 0,
// a bad argument exits 2 with what is wrong.
#include <gtest/gtest.h>

#include "python_participant.hpp"

namespace awj::system_test {
namespace {

TEST(PythonParticipants, HelpExitsZeroAndABadArgumentExitsTwoNamingIt) {
  for (const char* script : {"rigid_plate.py", "sphere_stream.py"}) {
    const Result help = run_python(script, "--help");
    EXPECT_EQ(help.exit_code, 0) << script << help.output;
    EXPECT_NE(help.output.find("--connect ENDPOINT"), std::string::npos) << help.output;
    for (const char* bad : {"", "--connect", "--connect tcp://127.0.0.1:0", "--connect tcp://x:1 --join-timeout 0",
                            "--connect tcp://x:1 --bogus"}) {
      const Result r = run_python(script, bad);
      EXPECT_EQ(r.exit_code, 2) << script << " " << bad << ": " << r.output;
      EXPECT_NE(r.output.find(script), std::string::npos) << r.output;
    }
  }
  const Result plate = run_python("rigid_plate.py", "--connect tcp://x:1 --cells 0,4");
  EXPECT_EQ(plate.exit_code, 2) << plate.output;
  EXPECT_NE(plate.output.find("--cells"), std::string::npos) << plate.output;
  const Result stream = run_python("sphere_stream.py", "--connect tcp://x:1 --radius -1");
  EXPECT_EQ(stream.exit_code, 2) << stream.output;
  EXPECT_NE(stream.output.find("--radius"), std::string::npos) << stream.output;
}

}  // namespace
}  // namespace awj::system_test
