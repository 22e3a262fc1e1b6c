// Bad configuration is rejected with std::invalid_argument naming the field.

#include <gtest/gtest.h>

#include <string>

#include "fem_solver/solver.hpp"
#include "test_support.hpp"

namespace awj::fem {
namespace {

using test::rejection;

TEST(ConfigValidation, InvalidConfigurationThrowsNamingTheField) {
  Config c;
  c.material.poisson = 0.5;
  EXPECT_NE(rejection(c).find("material.poisson"), std::string::npos);
  c = Config{};
  c.material.density = -1;
  EXPECT_NE(rejection(c).find("material.density"), std::string::npos);
  c = Config{};
  c.time_step_scale = 1.5;
  EXPECT_NE(rejection(c).find("time_step_scale"), std::string::npos);
  c = Config{};
  c.hourglass_coefficient = -0.1;
  EXPECT_NE(rejection(c).find("hourglass_coefficient"), std::string::npos);
  c = Config{};
  c.mesh.y.cells = 0;
  EXPECT_NE(rejection(c).find("mesh.y.cells"), std::string::npos);
  c = Config{};
  c.walls.push_back(RigidWall{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  EXPECT_NE(rejection(c).find("walls[0].normal"), std::string::npos);
  EXPECT_EQ(rejection(Config{}), "accepted");
}

TEST(ConfigValidation, StepRejectsNonPositiveDt) {
  Solver solver(Config{});
  EXPECT_THROW(solver.step(0.0), std::invalid_argument);
  EXPECT_THROW(solver.advance_to(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace awj::fem
