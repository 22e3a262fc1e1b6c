// What a case needs is estimated before anything starts
// (protocol/case_estimate.hpp), and a case that cannot fit this machine or
// would never finish is refused at the line of the field that drives it.
#include <gtest/gtest.h>

#include <cmath>

#include "case_text.hpp"
#include "protocol/case_estimate.hpp"
#include "protocol/case_file.hpp"
#include "protocol/machine_memory.hpp"

namespace awj::protocol {
namespace {

using test::refusal;
using test::replace;

cases::Case source_case(const std::string& name) { return load_case(std::string(AWJ_SOURCE_DIR) + "/cases/" + name); }

TEST(CaseEstimate, MeshCountsAreTheMeshersOwn) {
  // cases/bench_block_100k.textproto: 47 x 47 x 46 bricks, 48 x 48 x 47 nodes.
  CaseEstimate e = estimate_case(source_case("bench_block_100k.textproto"));
  EXPECT_EQ(e.elements, 101614);
  EXPECT_EQ(e.nodes, 108288);
  // docs/cases.md, the Taylor bar: 1875 hexahedra of a quarter O-grid, whose
  // 2366 nodes tests/fem/taylor_bar_test.cpp runs.
  e = estimate_case(source_case("taylor_bar.textproto"));
  EXPECT_EQ(e.elements, 1875);
  EXPECT_EQ(e.nodes, 2366);
}

TEST(CaseEstimate, FullIntegrationAddsTheGaussPointsOfEveryElement) {
  // fem_solver/selective_reduced_hex.hpp: 8 points x 15 doubles of history
  // per fully integrated brick and its 5 B of index and flag; with regions,
  // every element is still counted (an upper bound).
  const std::string block = R"(end_time: 1e-6
fem { mesh { x { min: 0 max: 1e-3 cells: 10 } y { min: 0 max: 1e-3 cells: 10 } z { min: 0 max: 1e-3 cells: 10 } }
      FULL }
)";
  auto gauss_points = [&](const std::string& full) {
    const CaseEstimate e = estimate_case(parse_case(replace(block, "FULL", full), "block.textproto"));
    for (const Demand& d : e.demands)
      if (d.what == "fem: Gauss points of the fully integrated bricks") return d;
    return Demand{};
  };
  EXPECT_EQ(gauss_points("").count, 0);
  const Demand all = gauss_points("full_integration { }");
  EXPECT_EQ(all.count, 1000);
  EXPECT_EQ(all.bytes, 1000 * (8 * 15 * 8 + 5.0));
  EXPECT_EQ(all.field, "fem.full_integration");
  EXPECT_EQ(gauss_points("full_integration { region { lo { x: 0 y: 0 z: 0 } hi { x: 1e-4 y: 1e-4 z: 1e-4 } } }").count,
            1000);
}

TEST(CaseEstimate, JetParticlesAreTheLatticeCountWithinTheDiscsRim) {
  // cases/jet_on_plate.textproto: 8100 particles (docs/cases.md). The disc's
  // area in lattice cells misses the lattice points on its rim: ten across
  // the jet, a rim of about pi n / 2 = 16 of 81 points, of which a sixth.
  const CaseEstimate e = estimate_case(source_case("jet_on_plate.textproto"));
  EXPECT_NEAR(e.fluid_particles, 8100, 0.03 * 8100);
}

const char* kSmallBlock = R"(end_time: 1e-6
sph {
  water { eos { c0: 1480 } }
  block { region { lo { x: 0 y: 0 z: 0 } hi { x: 1e-4 y: 1e-4 z: 1e-4 } } spacing: 1e-5 }
}
)";

TEST(CaseEstimate, AGrainColumnCountsItsGrains) {
  // cases/awjm_coarse_100MPa.textproto: besides its water sites, the 6 mm
  // column in the 1.02 mm tube holds round(phi_a V / V_g) = 37 grains of
  // 0.18 mm (phi_a = 0.0228, docs/awjm.md); grains of 0.018 mm, a thousand
  // times as many.
  cases::Case c = source_case("awjm_coarse_100MPa.textproto");
  const double with_grains = estimate_case(c).fluid_particles;
  c.mutable_sph()->mutable_abrasive()->set_grain_diameter(0.0);
  const double water = estimate_case(c).fluid_particles;
  EXPECT_NEAR(with_grains - water, 37, 0.5);
  c.mutable_sph()->mutable_abrasive()->set_grain_diameter(0.018e-3);
  // phi_a V / V_g = 0.02279 x 4.903 mm^3 / 3.054e-6 mm^3 = 36 590, to the 4 digits of phi_a.
  EXPECT_NEAR(estimate_case(c).fluid_particles - water, 36590, 1e-3 * 36590);
}

TEST(CaseEstimate, RunOfMoreThanABillionStepsIsRefusedAtEndTime) {
  // 0.1 s at cfl h / c0 = 0.2 x 1.3e-6 / 20000 = 1.3e-11 s: 7.7e9 steps.
  std::string text = replace(kSmallBlock, "end_time: 1e-6", "end_time: 0.1");
  text = replace(text, "c0: 1480", "c0: 20000");
  text = replace(text, "spacing: 1e-5", "spacing: 1e-6");
  const std::string m = refusal(text);
  EXPECT_NE(m.find("cases/bad.textproto:1: end_time = 0.1: the run would take about 7.69e+09 SPH steps of 1.3e-11 s"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("more than the 1e+09 no run finishes"), std::string::npos) << m;
}

TEST(CaseEstimate, WindowsCutByMaxWindowAreRefusedAtMaxWindow) {
  // 1 ms in windows of 1e-13 s.
  const std::string text = replace(kSmallBlock, "end_time: 1e-6", "end_time: 1e-3");
  const std::string m = refusal(text + "coupling {\n window { max_window: 1e-13 }\n}\n");
  EXPECT_NE(m.find("cases/bad.textproto:7: coupling.window.max_window = 1e-13: the run would take about 1e+10 coupling "
                   "windows of 1e-13 s (set by coupling.window.max_window)"),
            std::string::npos)
      << m;
}

// What cannot fit is refused; a machine that has the memory for it runs it.
void expect_refused_for_memory(const std::string& text, const std::string& where) {
  const std::string m = refusal(text);
  if (m.empty()) {
    EXPECT_LE(estimate_case(parse_case(text, "big")).bytes, machine_memory().bytes);
    GTEST_SKIP() << "this machine has the memory for it";
  }
  EXPECT_NE(m.find("cases/bad.textproto:" + where + ": the case needs about "), std::string::npos) << m;
  EXPECT_NE(m.find(" of this machine ("), std::string::npos) << m;
}

TEST(CaseEstimate, BoxMeshOfAThousandCubedCellsIsRefusedBeforeItAllocates) {
  expect_refused_for_memory(R"(end_time: 1e-6
fem { mesh { x { min: 0 max: 1 cells: 1000 }
             y { min: 0 max: 1 cells: 1000 }
             z { min: 0 max: 1 cells: 1000 } } }
)", "2: fem.mesh.x.cells = 1000");
}

TEST(CaseEstimate, JetAtOneMicrometreSpacingIsRefusedBeforeItAllocates) {
  expect_refused_for_memory(R"(end_time: 1e-6
sph {
  jet { tip { x: 0 y: 0 z: 1e-3 } direction { x: 0 y: 0 z: -1 }
        diameter: 1e-3 length: 1e-3 speed: 300
        spacing: 1e-6 }
}
)", "5: sph.jet[0].spacing = 1e-06");
}

}  // namespace
}  // namespace awj::protocol
