// The FEM mesh fields of a case: exactly one of mesh, gmsh, cylinder; the
// Gmsh file's path made absolute from the case file's folder (the FEM
// participant gets the case over the wire); fixed[].group naming a physical
// surface of that file. Bad input is refused with file:line, field, value and
// what is allowed (docs/cases.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "../fem/gmsh_test_mesh.hpp"
#include "protocol/case_file.hpp"

namespace awj::protocol {
namespace {

namespace fs = std::filesystem;

const char* kCylinder = R"(end_time: 1e-6
fem {
  cylinder { radius: 3.2e-3 length: 32.4e-3 core_cells: 2 ring_cells: 2 axial_cells: 4 }
}
)";

const char* kGmsh = R"(end_time: 1e-6
fem {
  gmsh { file: "two_cubes.msh" }
  fixed { group: "bottom" z: true }
}
)";

// A folder holding the two-cube mesh of tests/fem/gmsh_test_mesh.hpp.
class FemMeshCase : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("awj_fem_mesh_case_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "two_cubes.msh") << fem::test::kTwoCubesMsh;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string case_name() const { return (dir_ / "bad.textproto").string(); }

  std::string refusal(const std::string& text) const {
    try {
      parse_case(text, case_name());
    } catch (const CaseError& e) {
      return e.what();
    }
    return "(accepted)";
  }

  fs::path dir_;
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST_F(FemMeshCase, CylinderIsAcceptedWithFullCylinderByDefault) {
  const cases::Case c = parse_case(kCylinder, case_name());
  EXPECT_FALSE(c.fem().cylinder().quarter());
  EXPECT_EQ(c.fem().cylinder().axial_cells(), 4);
}

TEST_F(FemMeshCase, CylinderWithoutRadiusIsRefusedWithWhatToAdd) {
  const std::string m = refusal(replace(kCylinder, "radius: 3.2e-3 ", ""));
  EXPECT_NE(m.find(case_name() + ":3: fem.cylinder.radius: missing; it must be > 0 (m)"), std::string::npos) << m;
}

TEST_F(FemMeshCase, CylinderWithZeroCoreCellsIsOutOfRange) {
  const std::string m = refusal(replace(kCylinder, "core_cells: 2", "core_cells: 0"));
  EXPECT_NE(m.find(case_name() + ":3: fem.cylinder.core_cells = 0: out of range: it must be in [1, 2000] (cells)"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, CylinderWithNegativeLengthIsOutOfRange) {
  const std::string m = refusal(replace(kCylinder, "length: 32.4e-3", "length: -1"));
  EXPECT_NE(m.find("fem.cylinder.length = -1: out of range: it must be > 0 (m)"), std::string::npos) << m;
}

TEST_F(FemMeshCase, TwoMeshesAreRefusedNamingBoth) {
  const std::string text =
      replace(kCylinder, "fem {\n", "fem {\n  mesh { x { min: 0 max: 1 cells: 1 } y { min: 0 max: 1 cells: 1 } z { min: 0 max: 1 cells: 1 } }\n");
  const std::string m = refusal(text);
  EXPECT_NE(m.find(case_name() + ":4: fem.cylinder: the case gives both 'mesh' and 'cylinder': give exactly one of "
                                 "mesh, gmsh and cylinder"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, NoMeshAtAllListsTheThreeKinds) {
  const std::string m = refusal("end_time: 1\nfem { }\n");
  EXPECT_NE(m.find(":2: fem.mesh: missing. Add 'mesh {"), std::string::npos) << m;
  EXPECT_NE(m.find("'gmsh { file: \"NAME.msh\" }'"), std::string::npos) << m;
  EXPECT_NE(m.find("'cylinder { radius:"), std::string::npos) << m;
}

TEST_F(FemMeshCase, GmshPathIsMadeAbsoluteFromTheCaseFilesFolder) {
  const cases::Case c = parse_case(kGmsh, case_name());
  EXPECT_EQ(c.fem().gmsh().file(), fs::absolute(dir_ / "two_cubes.msh").lexically_normal().string());
  EXPECT_DOUBLE_EQ(c.fem().gmsh().scale(), 1.0);
  EXPECT_EQ(c.fem().fixed(0).group(), "bottom");
}

// The coupler sends the mesh with the case: embed_mesh_file puts the file's
// text, byte for byte, into gmsh.content, so that a solver on another
// machine reads no file. A case may not set it itself.
TEST_F(FemMeshCase, TheMeshFileTravelsWithTheCaseAndACaseMayNotSetItsText) {
  cases::Case c = parse_case(kGmsh, case_name());
  EXPECT_FALSE(c.fem().gmsh().has_content());
  protocol::embed_mesh_file(*c.mutable_fem());
  EXPECT_EQ(c.fem().gmsh().content(), fem::test::kTwoCubesMsh);
  cases::Case box = parse_case("end_time: 1e-6\nfem { mesh { x { min: 0 max: 1 cells: 1 } y { min: 0 max: 1 cells: 1 }"
                               " z { min: 0 max: 1 cells: 1 } } }\n", case_name());
  protocol::embed_mesh_file(*box.mutable_fem());
  EXPECT_FALSE(box.fem().has_gmsh());
  const std::string m = refusal(replace(kGmsh, "file: \"two_cubes.msh\"", "file: \"two_cubes.msh\" content: \"x\""));
  EXPECT_NE(m.find(":3: fem.gmsh.content: is filled by the coupler"), std::string::npos) << m;
}

TEST_F(FemMeshCase, GmshWithoutFileIsRefused) {
  const std::string m = refusal(replace(kGmsh, "file: \"two_cubes.msh\"", ""));
  EXPECT_NE(m.find(case_name() + ":3: fem.gmsh.file: missing. Add 'file: \"NAME.msh\"'"), std::string::npos) << m;
}

TEST_F(FemMeshCase, MissingGmshFileIsRefusedWithWhereItWasLookedFor) {
  const std::string m = refusal(replace(kGmsh, "two_cubes.msh", "sub/none.msh"));
  EXPECT_NE(m.find(case_name() + ":3: fem.gmsh.file = \"" + (dir_ / "sub/none.msh").string() +
                   "\": cannot open it (a relative path is taken from the case file's folder)"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, ZeroGmshScaleIsOutOfRange) {
  const std::string m = refusal(replace(kGmsh, "file: \"two_cubes.msh\"", "file: \"two_cubes.msh\" scale: 0"));
  EXPECT_NE(m.find(case_name() + ":3: fem.gmsh.scale = 0: out of range: it must be > 0 (1e-3 for a mesh in mm)"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, Version2GmshFileIsRefusedWithHowToWrite41) {
  std::string text = fem::test::kTwoCubesMsh;
  std::ofstream(dir_ / "old.msh") << replace(text, "4.1 0 8", "2.2 0 8");
  const std::string m = refusal(replace(kGmsh, "two_cubes.msh", "old.msh"));
  EXPECT_NE(m.find("fem.gmsh.file = \"" + (dir_ / "old.msh").string() +
                   "\": not an ASCII MSH 4.1 file (format line '2.2 0 8'). Write it with 'gmsh -3 -format msh41"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, DeviceAsGmshFileIsRefusedInsteadOfReadForever) {
  const std::string m = refusal(replace(kGmsh, "two_cubes.msh", "/dev/zero"));
  EXPECT_NE(m.find(case_name() + ":3: fem.gmsh.file = \"/dev/zero\": it is not a regular file (a device, a pipe or "
                                 "a folder)"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, NodeCountTheFileCannotHoldIsRefusedBeforeTheReaderReservesIt) {
  std::string text = fem::test::kTwoCubesMsh;
  std::ofstream(dir_ / "lying.msh") << replace(text, "$Nodes\n2 13 5 1000", "$Nodes\n2 2000000000 5 1000");
  const std::string m = refusal(replace(kGmsh, "two_cubes.msh", "lying.msh"));
  EXPECT_NE(m.find(case_name() + ":3: fem.gmsh.file = \"" + (dir_ / "lying.msh").string() +
                   "\": its header counts 2000000000 nodes and 7 elements, more than its"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, UnknownGroupIsRefusedListingThePhysicalSurfaces) {
  const std::string m = refusal(replace(kGmsh, "group: \"bottom\"", "group: \"botom\""));
  EXPECT_NE(m.find(case_name() + ":4: fem.fixed[0].group = \"botom\": no physical surface of that name in " +
                   (dir_ / "two_cubes.msh").string() + "; it has: bottom, top"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, GroupNamingAVolumeIsRefused) {
  const std::string m = refusal(replace(kGmsh, "group: \"bottom\"", "group: \"body\""));
  EXPECT_NE(m.find("fem.fixed[0].group = \"body\": is a physical group of dimension 3"), std::string::npos) << m;
}

TEST_F(FemMeshCase, GroupWithoutGmshMeshIsRefused) {
  const std::string text = replace(kCylinder, "axial_cells: 4 }\n", "axial_cells: 4 }\n  fixed { group: \"bottom\" z: true }\n");
  const std::string m = refusal(text);
  EXPECT_NE(m.find(case_name() + ":4: fem.fixed[0].group = \"bottom\": a group names a Gmsh physical surface, and "
                                 "this case has no 'gmsh' mesh"),
            std::string::npos)
      << m;
}

TEST_F(FemMeshCase, RegionAndGroupTogetherAreRefused) {
  const std::string m = refusal(
      replace(kGmsh, "group: \"bottom\"", "region { lo { x: 0 y: 0 z: 0 } hi { x: 1 y: 1 z: 0 } } group: \"bottom\""));
  EXPECT_NE(m.find("fem.fixed[0].group: the entry gives both 'region' and 'group': give exactly one of them"),
            std::string::npos)
      << m;
}

}  // namespace
}  // namespace awj::protocol
