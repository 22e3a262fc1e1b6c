// fem.penetration: where fem_solver measures the depth of penetration
// (fem_solver/penetration.hpp). The reader fills in the defaults, makes
// direction unit and profile_direction unit and perpendicular to it; bad
// input is refused with file:line, field, value and what is allowed
// (docs/cases.md).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "case_text.hpp"

namespace awj::protocol {
namespace {

using test::refusal;

// The probe stands on line 4.
const char* kBlock = R"(end_time: 1e-6
fem {
  mesh { x { min: 0 max: 1e-3 cells: 2 } y { min: 0 max: 1e-3 cells: 2 } z { min: 0 max: 1e-3 cells: 2 } }
  penetration { PROBE }
}
)";
const char* kEntry = "entry { x: 5e-4 y: 5e-4 z: 1e-3 } ";

std::string with(const std::string& probe) { return test::replace(kBlock, "PROBE", probe); }

cases::PenetrationProbe read(const std::string& probe) {
  return parse_case(with(probe), "valid").fem().penetration();
}

TEST(CaseFilePenetration, DefaultsAreFilledIn) {
  const double tol = 0;  // reference: the defaults of case.proto, exactly
  const cases::PenetrationProbe p = read(kEntry);
  EXPECT_DOUBLE_EQ(p.entry().z(), 1e-3);
  EXPECT_NEAR(p.direction().x(), 0.0, tol);
  EXPECT_NEAR(p.direction().y(), 0.0, tol);
  EXPECT_NEAR(p.direction().z(), -1.0, tol);
  EXPECT_NEAR(p.profile_direction().x(), 1.0, tol);
  EXPECT_NEAR(p.profile_direction().y(), 0.0, tol);
  EXPECT_NEAR(p.profile_direction().z(), 0.0, tol);
  EXPECT_NEAR(p.profile_half_width(), 2e-3, tol);
  EXPECT_EQ(p.profile_points(), 41);
}

TEST(CaseFilePenetration, DirectionIsNormalisedAndTheProfileMadePerpendicular) {
  // Reference: d = (1, 0, -1)/sqrt 2; Gram-Schmidt of (1, 0, 0): (1, 0, 1)/sqrt 2.
  const double tol = 1e-15, r = std::sqrt(0.5);
  const cases::PenetrationProbe p =
      read(std::string(kEntry) + "direction { x: 3 y: 0 z: -3 } profile_direction { x: 2 y: 0 z: 0 } "
                                 "profile_half_width: 1e-3 profile_points: 2");
  EXPECT_NEAR(p.direction().x(), r, tol);
  EXPECT_NEAR(p.direction().y(), 0.0, tol);
  EXPECT_NEAR(p.direction().z(), -r, tol);
  EXPECT_NEAR(p.profile_direction().x(), r, tol);
  EXPECT_NEAR(p.profile_direction().y(), 0.0, tol);
  EXPECT_NEAR(p.profile_direction().z(), r, tol);
  EXPECT_DOUBLE_EQ(p.profile_half_width(), 1e-3);
  EXPECT_EQ(p.profile_points(), 2);
}

TEST(CaseFilePenetration, MissingEntryIsRefusedWithWhatToAdd) {
  const std::string m = refusal(with("direction { x: 0 y: 0 z: -1 }"));
  EXPECT_NE(m.find("cases/bad.textproto:4: fem.penetration.entry: missing. Add e.g. '{ x: 0 y: 0 z: 0 }'"),
            std::string::npos)
      << m;
  const std::string z = refusal(with("entry { x: 0 y: 0 }"));
  EXPECT_NE(z.find("cases/bad.textproto:4: fem.penetration.entry.z: missing"), std::string::npos) << z;
}

TEST(CaseFilePenetration, ZeroOrInfiniteDirectionIsRefused) {
  const std::string zero = refusal(with(std::string(kEntry) + "direction { x: 0 y: 0 z: 0 }"));
  EXPECT_NE(zero.find("cases/bad.textproto:4: fem.penetration.direction = (0, 0, 0): must not be the zero vector"),
            std::string::npos)
      << zero;
  const std::string inf = refusal(with(std::string(kEntry) + "direction { x: inf y: 0 z: -1 }"));
  EXPECT_NE(inf.find("cases/bad.textproto:4: fem.penetration.direction.x = inf: out of range: it must be a finite "
                     "number"),
            std::string::npos)
      << inf;
}

TEST(CaseFilePenetration, ProfileDirectionZeroOrAlongTheJetIsRefused) {
  const std::string zero = refusal(with(std::string(kEntry) + "profile_direction { x: 0 y: 0 z: 0 }"));
  EXPECT_NE(zero.find("cases/bad.textproto:4: fem.penetration.profile_direction = (0, 0, 0): must not be the zero "
                      "vector"),
            std::string::npos)
      << zero;
  // |cos| = 0.995 / sqrt(0.01 + 0.995^2) = 0.99499 >= 0.99 with the default direction (0, 0, -1).
  const std::string along = refusal(with(std::string(kEntry) + "profile_direction { x: 0.1 y: 0 z: 0.995 }"));
  EXPECT_NE(along.find("cases/bad.textproto:4: fem.penetration.profile_direction = (0.1, 0, 0.995): nearly "
                       "parallel to direction (|cos| = 0.99498"),
            std::string::npos)
      << along;
  EXPECT_NE(along.find("it must be < 0.99"), std::string::npos) << along;
}

TEST(CaseFilePenetration, HalfWidthNotPositiveOrNotFiniteIsRefused) {
  const std::pair<const char*, const char*> given_shown[] = {{"0", "0"}, {"-1e-3", "-0.001"}, {"inf", "inf"}};
  for (const auto& [bad, shown] : given_shown) {
    const std::string m = refusal(with(std::string(kEntry) + "profile_half_width: " + bad));
    EXPECT_NE(m.find(std::string("cases/bad.textproto:4: fem.penetration.profile_half_width = ") + shown +
                     ": out of range: it must be > 0 (m)"),
              std::string::npos)
        << m;
  }
}

TEST(CaseFilePenetration, ProfilePointsOutsideTwoToTenThousandAreRefused) {
  for (const char* bad : {"1", "10001"}) {
    const std::string m = refusal(with(std::string(kEntry) + "profile_points: " + bad));
    EXPECT_NE(m.find(std::string("cases/bad.textproto:4: fem.penetration.profile_points = ") + bad +
                     ": out of range: it must be in [2, 10000] (points)"),
              std::string::npos)
        << m;
  }
}

TEST(CaseFilePenetration, FootprintRadiusIsOffByDefaultAndNegativeOrInfiniteIsRefused) {
  EXPECT_EQ(read(kEntry).footprint_radius(), 0.0);
  EXPECT_DOUBLE_EQ(read(std::string(kEntry) + "footprint_radius: 0.51e-3").footprint_radius(), 0.51e-3);
  for (const auto& [bad, shown] : {std::pair{"-1e-3", "-0.001"}, std::pair{"inf", "inf"}}) {
    const std::string m = refusal(with(std::string(kEntry) + "footprint_radius: " + bad));
    EXPECT_NE(m.find(std::string("cases/bad.textproto:4: fem.penetration.footprint_radius = ") + shown),
              std::string::npos)
        << m;
  }
}

}  // namespace
}  // namespace awj::protocol
