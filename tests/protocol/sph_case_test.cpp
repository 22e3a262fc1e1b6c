// The SPH case fields of issue 3 (materials, walls, blocks, inlets, cutting
// conditions, variable h, region of interest): documented defaults, and bad
// values refused with file:line, field, value and what is allowed.
#include <gtest/gtest.h>

#include "case_text.hpp"
#include "protocol/case_file.hpp"

namespace awj::protocol {
namespace {

// A valid SPH-only case; tests break one thing at a time.
const char* kValid = R"(
title: "t"
end_time: 1e-6
sph {
  abrasive { }
  numerics { smoothing_length: DENSITY }
  jet { tip { x: 0 y: 0 z: 1e-3 } direction { x: 0 y: 0 z: -1 }
        diameter: 1e-3 length: 2e-3 speed: 300 spacing: 1e-4 abrasive_volume_fraction: 0.02 }
  block { region { lo { x: 0 y: 0 z: 0 } hi { x: 1e-3 y: 1e-3 z: 1e-3 } } spacing: 1e-4 }
  wall { origin { x: 0 y: 0 z: 0 } edge_u { x: 1e-3 y: 0 z: 0 } edge_v { x: 0 y: 1e-3 z: 0 } spacing: 1e-4 }
  inlet { centre { x: 0 y: 0 z: 2e-3 } direction { x: 0 y: 0 z: -1 } speed: 300 spacing: 1e-4
          water_mass_flow: 0.02 abrasive_mass_flow: 0.002 }
  cutting { pump_pressure: 100e6 nozzle_exit { x: 0 y: 0 z: 3e-3 } direction { x: 0 y: 0 z: -1 } spacing: 2e-4 }
  region_of_interest { lo { x: -1 y: -1 z: -1 } hi { x: 1 y: 1 z: 1 } }
}
)";

using test::refusal;
using test::replace;

void expect_refused(const std::string& text, const std::string& where, const std::string& what) {
  const std::string m = refusal(text);
  EXPECT_NE(m.find("cases/bad.textproto:" + where), std::string::npos) << m;
  EXPECT_NE(m.find(what), std::string::npos) << m;
}

TEST(SphCase, DefaultsAreTheDocumentedOnes) {
  const cases::Case c = parse_case(kValid, "valid");
  const auto& a = c.sph().abrasive();
  EXPECT_EQ(a.name(), "abrasive");
  EXPECT_DOUBLE_EQ(a.solid_density(), 4100.0);  // garnet
  EXPECT_DOUBLE_EQ(a.sound_speed(), 9030.0);    // Wang et al. 2010, after Eq. (16)
  EXPECT_DOUBLE_EQ(a.moisture_fraction(), 0.0);
  EXPECT_DOUBLE_EQ(c.sph().numerics().hmin(), 0.2);  // LS-DYNA *SECTION_SPH
  EXPECT_DOUBLE_EQ(c.sph().numerics().hmax(), 2.0);
  EXPECT_EQ(c.sph().seed(), 1u);
  const auto& cut = c.sph().cutting();
  EXPECT_DOUBLE_EQ(cut.orifice_diameter(), 0.33e-3);      // Wang et al. 2010, Table 1
  EXPECT_DOUBLE_EQ(cut.mixing_tube_diameter(), 1.02e-3);  // Table 1
  EXPECT_DOUBLE_EQ(cut.abrasive_mass_flow(), 2.56e-3);    // Table 1
  EXPECT_DOUBLE_EQ(cut.traverse_speed(), 23e-3 / 60);     // Table 1, 23 mm/min
  EXPECT_DOUBLE_EQ(cut.column_length(), 76e-3);           // sect. 4
  EXPECT_EQ(cut.form(), cases::CuttingConditions::COLUMN);
}

TEST(SphCase, ACoupledJetBelowTheArtificialViscosityItNeedsIsRefused) {
  // SPH alone may run at alpha 0.01 (the dam-break benchmark does); on a
  // target the steady force is then 7.4 % too high (docs/stability.md).
  const std::string sph_alone = replace(kValid, "numerics { smoothing_length: DENSITY }",
                                        "numerics { smoothing_length: DENSITY alpha: 0.01 }");
  EXPECT_NO_THROW(parse_case(sph_alone, "sph_alone"));
  const std::string with_target =
      sph_alone + "fem { mesh { x { min: -1e-3 max: 1e-3 cells: 2 } y { min: -1e-3 max: 1e-3 cells: 2 } "
                  "z { min: -1e-3 max: 0 cells: 1 } } }\n";
  expect_refused(with_target, "6:", "sph.numerics.alpha = 0.01: out of range for a jet on a target: it must be at least 0.1");
}

// With the surface support and particle shifting the water on the contact
// stays ordered, and alpha 0.05 kept jet_on_plate's steady force at +1.6 %
// (docs/stability.md); without either the floor stays 0.1.
TEST(SphCase, ShiftingWithTheSurfaceSupportLowersTheCoupledViscosityFloorToFiveHundredths) {
  const std::string coupled = R"(title: "t"
end_time: 1e-6
sph {
  numerics { alpha: 0.05 shifting: 2 }
  jet { tip { x: 0 y: 0 z: 1e-3 } direction { x: 0 y: 0 z: -1 } diameter: 1e-3 length: 2e-3 speed: 300 spacing: 1e-4 }
}
fem { mesh { x { min: -1e-3 max: 1e-3 cells: 2 } y { min: -1e-3 max: 1e-3 cells: 2 } z { min: -1e-3 max: 0 cells: 1 } } }
coupling { contact { surface_support: true } }
)";
  EXPECT_NO_THROW(parse_case(coupled, "coupled"));
  expect_refused(replace(coupled, "alpha: 0.05", "alpha: 0.04"), "4:",
                 "sph.numerics.alpha = 0.04: out of range for a jet on a target: it must be at least 0.05;");
  expect_refused(replace(coupled, "surface_support: true", "surface_support: false"), "4:",
                 "sph.numerics.alpha = 0.05: out of range for a jet on a target: it must be at least 0.1 (0.05 with "
                 "coupling.contact.surface_support, line 8; and sph.numerics.shifting >= 1, line 4)");
  expect_refused(replace(coupled, "shifting: 2", "shifting: 0.5"), "4:", "it must be at least 0.1 (0.05 with");
  // Above 2 a jet on a wall pushes too hard (+3.3 % at 3; docs/cases.md).
  expect_refused(replace(coupled, "shifting: 2", "shifting: 3"), "4:", "sph.numerics.shifting = 3: out of range");
}

TEST(SphCase, TheSurfaceSupportOnACoarseJetIsRefusedNamingTheSpacingThatWouldDo) {
  // Below 8 particles across a jet the supported steady force on
  // jet_on_plate was more than 2.4 % high (+5.5 % at 5; docs/stability.md).
  const std::string target = "fem { mesh { x { min: -1e-3 max: 1e-3 cells: 2 } y { min: -1e-3 max: 1e-3 cells: 2 } "
                             "z { min: -1e-3 max: 0 cells: 1 } } }\n"
                             "coupling { contact { surface_support: true } }\n";
  // The cutting jet: a 1.02 mm mixing tube at 0.2 mm spacing, 5.1 across.
  expect_refused(std::string(kValid) + target, "13:",
                 "sph.cutting.spacing = 0.0002: too coarse for coupling.contact.surface_support: the jet needs at "
                 "least 8 particles across its mixing tube diameter 0.00102 m, and has 5.1: make the spacing at most "
                 "0.0001275 m");
  EXPECT_NO_THROW(parse_case(replace(kValid, "spacing: 2e-4 }", "spacing: 1.2e-4 }") + target, "fine"));
}

// Abrasive grains (sph_solver/grain_forces.cpp) are point particles within
// the water's kernel: no larger than h, without walls or XSPH.
TEST(SphCase, GrainsLargerThanTheSmoothingLengthAreRefusedNamingTheSpacingThatWouldDo) {
  // The jet's h = 1.3 x 0.1 mm is below the 0.18 mm grain.
  expect_refused(replace(kValid, "abrasive { }", "abrasive { grain_diameter: 0.18e-3 }"), "8:",
                 "sph.jet[0].spacing = 0.0001: too fine for the grains (sph.abrasive.grain_diameter 0.00018 m): a grain "
                 "must be no larger than the water's smoothing length h = 1.3 x spacing = 0.00013 m. Use a spacing of "
                 "at least 0.0001384615385 m, or smaller grains");
}

TEST(SphCase, GrainsFinerThanAnInletsSmoothingLengthAWallOrXsphAreRefused) {
  std::string grains = replace(kValid, "abrasive { }", "abrasive { grain_diameter: 0.18e-3 }");
  grains = replace(grains, "speed: 300 spacing: 1e-4 abrasive", "speed: 300 spacing: 2e-4 abrasive");
  expect_refused(grains, "11:", "sph.inlet[0].spacing = 0.0001: too fine for the grains");
  const std::string coarse_inlet = replace(grains, "speed: 300 spacing: 1e-4\n", "speed: 300 spacing: 2e-4\n");
  expect_refused(coarse_inlet, "10:", "sph.wall: grains do not interact with SPH walls");
  const std::string no_wall = replace(coarse_inlet, "  wall { origin { x: 0 y: 0 z: 0 } edge_u { x: 1e-3 y: 0 z: 0 } edge_v { x: 0 y: 1e-3 z: 0 } spacing: 1e-4 }\n", "");
  const std::string accepted = replace(no_wall, "block { region { lo { x: 0 y: 0 z: 0 } hi { x: 1e-3 y: 1e-3 z: 1e-3 } } spacing: 1e-4 }",
                                       "block { region { lo { x: 0 y: 0 z: 0 } hi { x: 1e-3 y: 1e-3 z: 1e-3 } } spacing: 2e-4 }");
  EXPECT_NO_THROW(parse_case(accepted, "grains"));
  expect_refused(replace(accepted, "smoothing_length: DENSITY }", "smoothing_length: DENSITY xsph: 0.5 }"), "6:",
                 "sph.numerics.xsph = 0.5: XSPH would move the grains with the water");
}

TEST(SphCase, MoistureFractionOfOneIsRefused) {
  expect_refused(replace(kValid, "abrasive { }", "abrasive { moisture_fraction: 1 }"), "5:",
                 "sph.abrasive.moisture_fraction = 1: out of range: it must be in [0, 1)");
}

TEST(SphCase, NegativeAbrasiveDensityIsRefused) {
  expect_refused(replace(kValid, "abrasive { }", "abrasive { solid_density: -4100 }"), "5:",
                 "sph.abrasive.solid_density = -4100: out of range: it must be > 0 (kg/m^3)");
}

TEST(SphCase, ZeroAbrasiveSoundSpeedIsRefused) {
  expect_refused(replace(kValid, "abrasive { }", "abrasive { sound_speed: 0 }"), "5:",
                 "sph.abrasive.sound_speed = 0: out of range: it must be > 0 (m/s)");
}

TEST(SphCase, AbrasiveShareWithoutAnAbrasiveMaterialIsRefused) {
  expect_refused(replace(kValid, "abrasive { }", ""), "8:",
                 "sph.jet[0].abrasive_volume_fraction = 0.02: needs an abrasive material");
}

TEST(SphCase, AbrasiveVolumeFractionOfOneIsRefused) {
  expect_refused(replace(kValid, "abrasive_volume_fraction: 0.02", "abrasive_volume_fraction: 1"), "8:",
                 "sph.jet[0].abrasive_volume_fraction = 1: out of range: it must be in [0, 1)");
}

TEST(SphCase, HminAboveOneIsRefused) {
  expect_refused(replace(kValid, "smoothing_length: DENSITY", "smoothing_length: DENSITY hmin: 1.5"), "6:",
                 "sph.numerics.hmin = 1.5: out of range: it must be in (0, 1]");
}

TEST(SphCase, HmaxBelowOneIsRefused) {
  expect_refused(replace(kValid, "smoothing_length: DENSITY", "smoothing_length: DENSITY hmax: 0.5"), "6:",
                 "sph.numerics.hmax = 0.5: out of range: it must be in [1, 10]");
}

TEST(SphCase, UnknownSmoothingLengthOptionListsTheAllowedOnes) {
  const std::string m = refusal(replace(kValid, "smoothing_length: DENSITY", "smoothing_length: ADAPTIVE"));
  EXPECT_NE(m.find("cases/bad.textproto:6:"), std::string::npos) << m;
  EXPECT_NE(m.find("FIXED"), std::string::npos) << m;
  EXPECT_NE(m.find("RATE"), std::string::npos) << m;
}

TEST(SphCase, BlockWithHiBelowLoIsRefused) {
  expect_refused(replace(kValid, "hi { x: 1e-3 y: 1e-3 z: 1e-3 } } spacing", "hi { x: -1e-3 y: 1e-3 z: 1e-3 } } spacing"),
                 "9:", "sph.block[0].region.hi.x = -0.001: out of range: it must be greater than lo.x = 0");
}

TEST(SphCase, BlockWithoutSpacingIsRefused) {
  expect_refused(replace(kValid, "z: 1e-3 } } spacing: 1e-4 }", "z: 1e-3 } } }"), "9:",
                 "sph.block[0].spacing: missing");
}

TEST(SphCase, WallWithAZeroEdgeIsRefused) {
  expect_refused(replace(kValid, "edge_u { x: 1e-3 y: 0 z: 0 }", "edge_u { x: 0 y: 0 z: 0 }"), "10:",
                 "sph.wall[0].edge_u = (0, 0, 0): must not be the zero vector");
}

TEST(SphCase, WallWithoutSpacingIsRefused) {
  expect_refused(replace(kValid, "edge_v { x: 0 y: 1e-3 z: 0 } spacing: 1e-4 }", "edge_v { x: 0 y: 1e-3 z: 0 } }"), "10:",
                 "sph.wall[0].spacing: missing");
}

TEST(SphCase, InletWithoutWaterFlowIsRefused) {
  expect_refused(replace(kValid, "water_mass_flow: 0.02 ", ""), "11:", "sph.inlet[0].water_mass_flow: missing");
}

TEST(SphCase, NegativeInletAbrasiveFlowIsRefused) {
  expect_refused(replace(kValid, "abrasive_mass_flow: 0.002", "abrasive_mass_flow: -0.002"), "12:",
                 "sph.inlet[0].abrasive_mass_flow = -0.002: out of range: it must be >= 0 (kg/s)");
}

TEST(SphCase, InletSpacingAboveItsDiameterIsRefused) {
  expect_refused(replace(kValid, "speed: 300 spacing: 1e-4\n", "speed: 300 spacing: 1e-4 diameter: 0.5e-4\n"), "11:",
                 "sph.inlet[0].spacing = 0.0001: out of range: the particle spacing must not exceed the inlet diameter");
}

TEST(SphCase, ZeroPumpPressureIsRefused) {
  expect_refused(replace(kValid, "pump_pressure: 100e6", "pump_pressure: 0"), "13:",
                 "sph.cutting.pump_pressure = 0: out of range: it must be > 0 (Pa) and in [1e+06, 1e+09]");
}

TEST(SphCase, DischargeCoefficientAboveTheVelocityCoefficientIsRefused) {
  expect_refused(replace(kValid, "pump_pressure: 100e6", "pump_pressure: 100e6 discharge_coefficient: 0.99"), "13:",
                 "sph.cutting.discharge_coefficient = 0.99: out of range: it must be in (0, 0.98]");
}

TEST(SphCase, CuttingWithoutNozzleExitIsRefused) {
  expect_refused(replace(kValid, "nozzle_exit { x: 0 y: 0 z: 3e-3 } ", ""), "13:", "sph.cutting.nozzle_exit: missing");
}

TEST(SphCase, CuttingAbrasiveWithoutAnAbrasiveMaterialIsRefused) {
  std::string text = replace(kValid, "abrasive { }", "");
  text = replace(text, " abrasive_volume_fraction: 0.02", "");
  text = replace(text, " abrasive_mass_flow: 0.002", "");
  expect_refused(text, "13:", "sph.cutting.abrasive_mass_flow = 0.00256: needs an abrasive material");
}

TEST(SphCase, EfficiencyAboveOneIsRefused) {
  expect_refused(replace(kValid, "pump_pressure: 100e6", "pump_pressure: 100e6 momentum_transfer_efficiency: 1.2"), "13:",
                 "sph.cutting.momentum_transfer_efficiency = 1.2: out of range: it must be in (0, 1]");
}

TEST(SphCase, RegionOfInterestWithHiBelowLoIsRefused) {
  expect_refused(replace(kValid, "hi { x: 1 y: 1 z: 1 }", "hi { x: 1 y: 1 z: -2 }"), "14:",
                 "sph.region_of_interest.hi.z = -2: out of range: it must be greater than lo.z = -1");
}

TEST(SphCase, NegativeGravityRampIsRefused) {
  expect_refused(replace(kValid, "sph {", "sph {\n  gravity_ramp_time: -1"), "5:",
                 "sph.gravity_ramp_time = -1: out of range: it must be >= 0 (s)");
}

TEST(SphCase, NegativeParticleDiameterIsRefused) {
  expect_refused(replace(kValid, "abrasive { }", "abrasive { particle_diameter: -1e-4 }"), "5:",
                 "sph.abrasive.particle_diameter = -0.0001: out of range");
}

TEST(SphCase, APartWithoutParticlesIsRefusedNamingWhatToAdd) {
  const std::string text = R"(
end_time: 1e-6
sph { gravity { x: 0 y: 0 z: -9.81 } }
)";
  expect_refused(text, "3:", "the SPH part needs particles");
}

}  // namespace
}  // namespace awj::protocol
