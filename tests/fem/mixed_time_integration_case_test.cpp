// fem.mixed_time_integration through the case reader and the adapter (case
// -> Config, config_from_case): absent, a single rate; max_ratio 2^k, level
// k at most; a ratio that is not a power of two, or levels with a rigid
// wall, refused with file:line, field, value and what is allowed
// (docs/cases.md).

#include <gtest/gtest.h>

#include "fem_solver/adapter/config_from_case.hpp"
#include "protocol/case_file.hpp"
#include "../protocol/case_text.hpp"
#include "block_case.hpp"

namespace awj::fem {
namespace {

using protocol::test::refusal;
using test::block_case;

int max_level(const std::string& text) {
  return config_from_case(protocol::parse_case(text, "block.textproto").fem()).max_time_level;
}

TEST(MixedTimeIntegrationCase, AbsentIsSingleRateTheDefaultRatioIsEightAndARatioIsItsLevel) {
  EXPECT_EQ(max_level(block_case("")), 0);
  EXPECT_EQ(max_level(block_case("mixed_time_integration { }")), 3);
  EXPECT_EQ(max_level(block_case("mixed_time_integration { max_ratio: 1 }")), 0);
  EXPECT_EQ(max_level(block_case("mixed_time_integration { max_ratio: 64 }")), 6);
}

TEST(MixedTimeIntegrationCase, ARatioThatIsNotAPowerOfTwoOrOutOfRangeOrWithAWallIsRefused) {
  const std::string three = refusal(block_case("mixed_time_integration { max_ratio: 3 }"));
  EXPECT_NE(three.find("cases/bad.textproto:4: fem.mixed_time_integration.max_ratio = 3: not a power of two"),
            std::string::npos)
      << three;
  const std::string big = refusal(block_case("mixed_time_integration { max_ratio: 128 }"));
  EXPECT_NE(big.find("fem.mixed_time_integration.max_ratio = 128"), std::string::npos) << big;
  const std::string wall =
      refusal(block_case("wall { point { x: 0 y: 0 z: -1e-3 } normal { x: 0 y: 0 z: 1 } }\n  mixed_time_integration { }"));
  EXPECT_NE(wall.find("does not take rigid walls"), std::string::npos) << wall;
}

}  // namespace
}  // namespace awj::fem
