// The coupler's window sizing (docs/protocol.md, "Windows").
#include <gtest/gtest.h>

#include "coupler/coupling/window_policy.hpp"

namespace awj::coupler {
namespace {

TEST(WindowPolicy, LargestStableStepMakesTheOtherParticipantSubcycle) {
  WindowPolicy p;
  const WindowChoice c = choose_window(p, {{2e-8, 5e-8}, 0, 0, 1.0});
  EXPECT_DOUBLE_EQ(c.window, 5e-8);
  EXPECT_EQ(c.limited_by, "stable step");
}

TEST(WindowPolicy, SmallestBaseAndScale) {
  WindowPolicy p;
  p.largest_base = false;
  p.scale = 3;
  EXPECT_DOUBLE_EQ(choose_window(p, {{2e-8, 5e-8}, 0, 0, 1.0}).window, 6e-8);
}

TEST(WindowPolicy, ContactApproachLimitsTheWindow) {
  // a particle of radius 5e-5 m closing at 1000 m/s may close half its radius: 2.5e-8 s
  WindowPolicy p;
  const WindowChoice c = choose_window(p, {{2e-8, 5e-8}, 5e-5, 1000, 1.0});
  EXPECT_DOUBLE_EQ(c.window, 0.5 * 5e-5 / 1000);
  EXPECT_EQ(c.limited_by, "contact approach");
}

TEST(WindowPolicy, LastWindowEndsExactlyAtTheEndTime) {
  WindowPolicy p;
  const WindowChoice c = choose_window(p, {{2e-8}, 0, 0, 1.5e-8});
  EXPECT_DOUBLE_EQ(c.window, 1.5e-8);
  EXPECT_EQ(c.limited_by, "end time");
}

TEST(WindowPolicy, MaxWindowCaps) {
  WindowPolicy p;
  p.max_window = 1e-8;
  EXPECT_DOUBLE_EQ(choose_window(p, {{2e-8}, 0, 0, 1.0}).window, 1e-8);
}

}  // namespace
}  // namespace awj::coupler
