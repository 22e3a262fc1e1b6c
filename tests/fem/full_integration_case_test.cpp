// fem.full_integration through the case reader and the adapter (case ->
// Config, config_from_case): absent, every element is a one-point brick;
// empty, every element is fully integrated; with regions, the elements whose
// initial centre lies in one of them. A region that is not a box is refused
// with file:line, field, value and what is allowed (docs/cases.md).

#include <gtest/gtest.h>

#include "fem_solver/adapter/config_from_case.hpp"
#include "fem_solver/solver.hpp"
#include "protocol/case_file.hpp"
#include "../protocol/case_text.hpp"
#include "block_case.hpp"

namespace awj::fem {
namespace {

using protocol::test::refusal;
using test::block_case;

int fully_integrated(const std::string& text) {
  const Solver solver(config_from_case(protocol::parse_case(text, "block.textproto").fem()));
  return static_cast<int>(solver.fully_integrated_elements().size());
}

TEST(FullIntegrationCase, AbsentNoneEmptyAllARegionTheElementsWhoseCentreIsInIt) {
  EXPECT_EQ(fully_integrated(block_case("")), 0);
  EXPECT_EQ(fully_integrated(block_case("full_integration { }")), 32);
  // The 2 x 2 columns of the top layer around the centre: centres at x, y in
  // {0.375, 0.625} mm and z = -0.125 mm.
  EXPECT_EQ(fully_integrated(block_case("full_integration { region { lo { x: 0.25e-3 y: 0.25e-3 z: -0.25e-3 } "
                                   "hi { x: 0.75e-3 y: 0.75e-3 z: 0 } } }")),
            4);
  // Two regions: the union.
  EXPECT_EQ(fully_integrated(block_case("full_integration { region { lo { x: 0 y: 0 z: -1 } hi { x: 0.25e-3 y: 1 z: 1 } } "
                                   "region { lo { x: 0.75e-3 y: 0 z: -1 } hi { x: 1 y: 1 z: 1 } } }")),
            16);
}

TEST(FullIntegrationCase, AFlatOrHalfGivenRegionIsRefused) {
  const std::string flat = refusal(block_case("full_integration { region { lo { x: 0 y: 0 z: 0 } hi { x: 1 y: 1 z: 0 } } }"));
  EXPECT_NE(flat.find("cases/bad.textproto:4: fem.full_integration.region[0].hi.z = 0: out of range: it must be "
                      "greater than lo.z = 0"),
            std::string::npos)
      << flat;
  const std::string half = refusal(block_case("full_integration { region { lo { x: 0 y: 0 z: 0 } } }"));
  EXPECT_NE(half.find("fem.full_integration.region[0].hi: missing"), std::string::npos) << half;
}

}  // namespace
}  // namespace awj::fem
