// The coupler's window sizing (docs/protocol.md, "Windows").
// WindowInputs: {stable steps, approach time, stiffness time, region time, time left}.
#include <gtest/gtest.h>

#include "coupler/coupling/window_policy.hpp"

namespace awj::coupler {
namespace {

TEST(WindowPolicy, LargestStableStepMakesTheOtherParticipantSubcycle) {
  WindowPolicy p;
  const WindowChoice c = choose_window(p, {{2e-8, 5e-8}, 0, 0, 0, 1.0});
  EXPECT_DOUBLE_EQ(c.window, 5e-8);
  EXPECT_EQ(c.limited_by, "stable step");
}

// A participant without a stable step of its own reports a large one (a
// rigid plate: the end time); with no particle near the surface nothing else
// limits the window, which would then be the whole run. It is kMaxSubcycles
// steps of the other participant instead, scale or not.
TEST(WindowPolicy, NoParticipantSubcyclesMoreThanAThousandStepsInAWindow) {
  WindowPolicy p;
  p.scale = 2;
  const WindowChoice c = choose_window(p, {{3.5e-9, 32e-6}, 0, 0, 0, 27.9e-6});
  EXPECT_DOUBLE_EQ(c.window, kMaxSubcycles * 3.5e-9);
  EXPECT_EQ(c.limited_by, "sub-cycling");
  EXPECT_DOUBLE_EQ(kMaxSubcycles, 1000);
}

TEST(WindowPolicy, SmallestBaseAndScale) {
  WindowPolicy p;
  p.largest_base = false;
  p.scale = 3;
  EXPECT_DOUBLE_EQ(choose_window(p, {{2e-8, 5e-8}, 0, 0, 0, 1.0}).window, 6e-8);
}

TEST(WindowPolicy, ContactApproachLimitsTheWindow) {
  // a particle of radius 5e-5 m closing at 1000 m/s may close half its radius: 2.5e-8 s
  WindowPolicy p;
  const WindowChoice c = choose_window(p, {{2e-8, 5e-8}, 5e-5 / 1000, 0, 0, 1.0});
  EXPECT_DOUBLE_EQ(c.window, 0.5 * 5e-5 / 1000);
  EXPECT_EQ(c.limited_by, "contact approach");
}

TEST(WindowPolicy, ContactStiffnessLimitsTheWindow) {
  WindowPolicy p;
  const WindowChoice c = choose_window(p, {{2e-8, 5e-8}, 0, 3e-8, 0, 1.0});
  EXPECT_DOUBLE_EQ(c.window, 3e-8);
  EXPECT_EQ(c.limited_by, "contact stiffness");
  // The SOFT=1 stiffness of new contacts stays with the window before that
  // limit: a stiffness that followed it would shorten the windows without end.
  EXPECT_DOUBLE_EQ(c.reference, 5e-8);
  EXPECT_DOUBLE_EQ(choose_window(p, {{2e-8, 5e-8}, 0, 3e-8, 0, 4e-8}).reference, 5e-8);  // and the end time
}

TEST(WindowPolicy, AWindowCannotOutrunTheRegionTheParticlesWereSentFrom) {
  // No particle near the surface was sent (approach time 0), but one outside
  // the last region may close its margin in 4e-8 s: the window may not be
  // longer, whatever the stable steps allow (16 x 5e-8 s here).
  WindowPolicy p;
  p.scale = 16;
  const WindowInputs in{{2e-8, 5e-8}, 0, 0, 4e-8, 1.0};
  const WindowChoice c = choose_window(p, in);
  EXPECT_DOUBLE_EQ(c.window, 4e-8);
  EXPECT_EQ(c.limited_by, "region reach");
}

TEST(WindowPolicy, LastWindowEndsExactlyAtTheEndTime) {
  WindowPolicy p;
  const WindowChoice c = choose_window(p, {{2e-8}, 0, 0, 0, 1.5e-8});
  EXPECT_DOUBLE_EQ(c.window, 1.5e-8);
  EXPECT_EQ(c.limited_by, "end time");
}

TEST(WindowPolicy, LessThanTwoWindowsLeftAreSplitEvenly) {
  // 3.2e-8 s left with windows of 2e-8 s: two of 1.6e-8 s, not 2e-8 s and a
  // 1.2e-8 s remainder (and never a sliver, whatever is left).
  WindowPolicy p;
  const WindowChoice c = choose_window(p, {{2e-8}, 0, 0, 0, 3.2e-8});
  EXPECT_DOUBLE_EQ(c.window, 1.6e-8);
  EXPECT_EQ(c.limited_by, "end time, split evenly");
  EXPECT_DOUBLE_EQ(choose_window(p, {{2e-8}, 0, 0, 0, 1.6e-8}).window, 1.6e-8);
  for (const double left : {2.0000001e-8, 2.5e-8, 3.9999e-8, 4.1e-8, 7.3e-8}) {
    double t = 0, previous = 0, last = 0;
    while (t < left * (1 - 1e-12)) {
      previous = last;
      last = choose_window(p, {{2e-8}, 0, 0, 0, left - t}).window;
      t += last;
    }
    EXPECT_NEAR(t, left, 1e-20);
    if (previous > 0) {
      EXPECT_GE(last, 0.5 * previous) << "time left " << left;
    }
  }
}

TEST(WindowPolicy, MaxWindowCaps) {
  WindowPolicy p;
  p.max_window = 1e-8;
  EXPECT_DOUBLE_EQ(choose_window(p, {{2e-8}, 0, 0, 0, 1.0}).window, 1e-8);
}

}  // namespace
}  // namespace awj::coupler
