// A mesh that came with the case (gmsh.content, filled by the coupler for the
// Welcome) is built from that text: fem_solver reads no file, so a solver on
// another machine needs none. Reference: the two-cube file of
// gmsh_test_mesh.hpp, read from disk as before.
#include <gtest/gtest.h>

#include "fem_solver/adapter/config_from_case.hpp"
#include "fem_solver/gmsh_reader.hpp"
#include "gmsh_test_mesh.hpp"
#include "protocol/case.pb.h"

namespace awj::fem {
namespace {

TEST(GmshContent, AMeshSentWithTheCaseNeedsNoFileOnThisMachine) {
  cases::FemCase c;
  c.mutable_gmsh()->set_file("/nonexistent/on/this/machine/two_cubes.msh");
  c.mutable_gmsh()->set_scale(1e-3);
  c.mutable_gmsh()->set_content(test::kTwoCubesMsh);
  c.add_fixed()->set_group("bottom");
  const Config config = config_from_case(c);
  ASSERT_TRUE(config.hex_mesh);
  const GmshMesh reference = parse_gmsh(test::kTwoCubesMsh, "two_cubes.msh", 1e-3);
  EXPECT_EQ(config.hex_mesh->elements, reference.mesh.elements);
  EXPECT_EQ(config.hex_mesh->x, reference.mesh.x);
  EXPECT_EQ(config.hex_mesh->z, reference.mesh.z);
  ASSERT_EQ(config.fixed.size(), 1u);
  EXPECT_EQ(config.fixed[0].nodes, reference.node_groups.at("bottom"));
}

}  // namespace
}  // namespace awj::fem
