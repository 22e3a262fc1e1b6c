// What a run at a setting that cannot be trusted does (docs/stability.md):
// refused by the checker with the stable range, or stopped with exit 1 and
// a message naming what went wrong and the field to change; and what the
// last line of a run says of its energy. A jet at 1000 m/s with long windows
// and a jet at low artificial viscosity run to the end within every guard.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "protocol/case_file.hpp"
#include "run_support.hpp"

namespace awj::system_test {
namespace {

// cases/jet_on_plate with `from` replaced by `to` (each must occur once), to `end_time`.
std::string jet_on_plate_with(const std::string& out, const std::vector<std::pair<std::string, std::string>>& edits,
                              const std::string& end_time = "12e-6") {
  std::ifstream in(source_path("cases/jet_on_plate.textproto"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto edit = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "cases/jet_on_plate.textproto must contain " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  edit("end_time: 32e-6", "end_time: " + end_time);
  for (const auto& [from, to] : edits) edit(from, to);
  const std::string path = out + "/case.textproto";
  std::ofstream(path) << text;
  return path;
}

// SPH CFL 1.0 made the coupled energy grow 4.6 times: the checker refuses it,
// naming the line and the stable range.
TEST(Stability, AnUnstableCflIsRefusedAtItsLineWithTheStableRange) {
  const std::string out = fresh_out_dir("stability_cfl");
  const std::string case_file = jet_on_plate_with(out, {{"cfl: 0.2", "cfl: 1.0"}});
  const Result r = run_coupled(case_file, out, 25140);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::ifstream in(case_file);
  int line = 0, cfl_line = 0;
  for (std::string text; std::getline(in, text);)
    if (++line && text.find("cfl: 1.0") != std::string::npos) cfl_line = line;
  EXPECT_NE(r.output.find("case.textproto:" + std::to_string(cfl_line) + ": sph.numerics.cfl = 1: out of range"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("[0.01, 0.5]"), std::string::npos) << r.output;
}

// The last line of a finished run says energy created as such, with its sign
// (scripts/summary_line.sh, which run_coupled.sh calls). No setting the
// checker accepts creates energy in the coupled cases any more
// (docs/stability.md), so the line is tested on the summary of a run whose
// contact made 2.8 J: the jet gained it, lost none, and the residual is 0.
TEST(Stability, TheLastLineSaysEnergyCreatedByTheContactWithItsSign) {
  const std::string out = fresh_out_dir("stability_line");
  std::ofstream(out + "/coupler_summary.json")
      << "{\n  \"wall_seconds\": 1.5,\n  \"warning\": \"the coupled energy grew\",\n  \"results\": {\n"
         "    \"energy_balance\": {\n      \"jet_kinetic_energy_lost\": -2.8,\n      \"contact_energy\": -2.8,\n"
         "      \"jet_internal_energy_gained\": 0.25,\n      \"target_energy_gained\": 0.5,\n"
         "      \"residual\": 0,\n      \"energy_scale\": 1.0,\n      \"relative_error\": 0,\n"
         "      \"energy_growth\": 2.8,\n      \"relative_growth\": 2.8\n    },\n    \"particles_behind\": 3\n  }\n}\n";
  const Result r = run(source_path("scripts/summary_line.sh") + " " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("energy balance residual +0.00 % of the 1 J brought"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the contact CREATED 2.8 J (280.00 %)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("of the energy brought 50.0 % went into the target, 25.0 % into the jet's heat, -280.0 % into the contact"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("ENERGY CREATED +280.00 %"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3 particle-windows behind the surface"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run_coupled.sh: WARNING: the coupled energy grew"), std::string::npos) << r.output;
}

// The last line's hourglass check: the target's hourglass energy, eroded
// elements included, against its internal energy, likewise; above 10 % (the
// LS-DYNA guideline) the line says that the answer depends on the hourglass
// control and names the field that takes it out; at or below, nothing.
TEST(Stability, TheLastLineWarnsWhenTheTargetsHourglassEnergyIsAboveATenthOfItsInternalEnergy) {
  auto line = [](const std::string& name, double hourglass, double eroded_hourglass) {
    const std::string out = fresh_out_dir(name);
    std::ofstream(out + "/coupler_summary.json") << "{\n  \"wall_seconds\": 1.5\n}\n";
    std::ofstream(out + "/fem_solver_summary.json")
        << "{\n  \"results\": {\n    \"internal_energy_final\": 0.012,\n    \"hourglass_energy_final\": " << hourglass
        << ",\n    \"eroded_internal_energy\": 0.003,\n    \"eroded_hourglass_energy\": " << eroded_hourglass
        << "\n  }\n}\n";
    const Result r = run(source_path("scripts/summary_line.sh") + " " + out);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  };
  // 0.0135 + 0.0055 J against 0.012 + 0.003 J: 127 %.
  const std::string high = line("stability_hourglass_high", 0.0135, 0.0055);
  EXPECT_NE(high.find("run_coupled.sh: WARNING: the target's hourglass energy is 127 % of its internal energy"),
            std::string::npos)
      << high;
  EXPECT_NE(high.find("fem.full_integration"), std::string::npos) << high;
  // 0.001 + 0.0004 J against 0.015 J: 9.3 %, no warning.
  const std::string low = line("stability_hourglass_low", 0.001, 0.0004);
  EXPECT_EQ(low.find("hourglass"), std::string::npos) << low;
}

// The steady normal force of a jet_on_plate run against rho A v^2, over the
// phase JetOnPlate.SteadyNormalForceEqualsMomentumFluxRhoAV2 takes: from four
// jet-diameter transits after impact to two before the tail arrives.
struct SteadyForce {
  double force, expected;
};
SteadyForce steady_force(const std::string& case_file, const std::string& out) {
  const cases::Case c = protocol::load_case(case_file);
  const auto& jet = c.sph().jet(0);
  const double rho = c.sph().water().eos().rho0(), d = jet.diameter(), v = jet.speed(), len = jet.length();
  const double t_hit = (jet.tip().z() - jet.spacing() / 2) / v;
  const double t0 = t_hit + 4 * d / v, t1 = t_hit + len / v - 2 * d / v;
  EXPECT_LT(t1, c.end_time());
  auto h = read_csv(out + "/coupler_history.csv");
  const double f = -window_average(h["time"], h["window"], h["force_z"], t0, t1);
  const double expected = rho * M_PI * d * d / 4 * v * v;
  std::printf("steady normal force %.4f N over [%.3g, %.3g] s, rho A v^2 = %.4f N, error %.2f %%\n", f, t0, t1,
              expected, 100 * (f / expected - 1));
  return {f, expected};
}

// A jet at 1000 m/s with windows of 16 stable steps: its particles once
// ended below the 3 mm plate still moving at -950 m/s. Now none may get
// inside by more than its radius (the run would stop), and the steady force
// is the momentum flux. Tolerance 5 % (issue bound, as JetOnPlate's).
TEST(Stability, AJetAt1000MetresPerSecondAndWindowsOf16StepsStaysOutOfThePlate) {
  constexpr double kTolerance = 0.05;
  const std::string out = fresh_out_dir("stability_1000");
  // The jet passes in a third of the time: 32 us x 300/1000, a little more.
  const std::string case_file = jet_on_plate_with(
      out, {{"speed: 300", "speed: 1000"}, {"window { scale: 2 }", "window { scale: 16 }"}}, "10e-6");
  const Result r = run_coupled(case_file, out, 25142);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto history = read_csv(out + "/coupler_history.csv");
  for (const double n : history["particles_behind"]) ASSERT_EQ(n, 0.0);
  const SteadyForce f = steady_force(case_file, out);
  EXPECT_NEAR(f.force, f.expected, kTolerance * f.expected);
}

// Low dissipation at the contact: alpha = 0.05, no beta term, delta-SPH
// density diffusion 0.1 (as DualSPHysics runs its jets), the surface support
// (the fluid mirrored across the plate's tangent planes), the water taking no
// tension (it cavitates; pressure cutoff 0, as cases/jet_on_wall) and
// particle shifting at Skillen et al.'s A = 2, which keeps the thin sheet
// ordered where the viscosity no longer does. An inviscid jet turns on a
// plate without heating (Bernoulli) and leaves along it: the steady force is
// rho A v^2 and the jet's internal energy gain is at most 10 % of the kinetic
// energy it brought, over the steady phase and over the run (issue bounds:
// 3 % and 10 %), at the AWJM jets' 300 and 600 m/s (100 and 350 MPa give
// 320 and 600 m/s, docs/awjm.md). At alpha 1, beta 2 the heat is about 80 %;
// at 0.1 without shifting 14.8 %; at 0.01 without it the sheet lifts off and
// the force is 7.4 % high. The viscosity's share of the kinetic energy flux
// goes as alpha c / v: at 150 m/s the heat is 12.2 % (docs/cases.md,
// "jet_on_plate").
class LowViscosityJetOnPlate : public ::testing::TestWithParam<int> {};

TEST_P(LowViscosityJetOnPlate, WithShiftingTheJetKeepsItsEnergyAndGivesTheMomentumFlux) {
  constexpr double kForceTolerance = 0.03, kMaxHeat = 0.10;
  const int speed = GetParam();
  const std::string out = fresh_out_dir("stability_alpha_" + std::to_string(speed));
  // The column passes in 32 us at 300 m/s.
  const std::string case_file = jet_on_plate_with(
      out, {{"alpha: 1.0 beta: 2.0", "alpha: 0.05 beta: 0 density_diffusion: 0.1 shifting: 2"},
            {"contact { penalty_scale: 0.1 }", "contact { penalty_scale: 0.1 surface_support: true }"},
            {"  numerics {", "  water { pressure_cutoff: 0 }\n  numerics {"},
            {"speed: 300", "speed: " + std::to_string(speed)}},
      std::to_string(32.0 * 300 / speed) + "e-6");
  const Result r = run_coupled(case_file, out, 25143 + speed / 300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto history = read_csv(out + "/coupler_history.csv");
  for (const double n : history["particles_behind"]) ASSERT_EQ(n, 0.0);
  double planes = 0;
  for (const double n : history["support_planes"]) planes = std::max(planes, n);
  EXPECT_GT(planes, 0.0) << "the coupler sent no surface planes";
  const SteadyForce f = steady_force(case_file, out);
  EXPECT_NEAR(f.force, f.expected, kForceTolerance * f.expected);

  // The kinetic energy the jet brings per second, 1/2 rho A v^3, from the
  // moment its tip arrives until the column has gone in.
  const cases::Case c = protocol::load_case(case_file);
  const auto& jet = c.sph().jet(0);
  const double rho = c.sph().water().eos().rho0(), d = jet.diameter(), v = jet.speed(), len = jet.length();
  const double flux = 0.5 * rho * M_PI * d * d / 4 * v * v * v;
  const double t_hit = (jet.tip().z() - jet.spacing() / 2) / v;
  const double t0 = t_hit + 4 * d / v, t1 = t_hit + len / v - 2 * d / v;
  const std::vector<double>& time = history["time"];
  const std::vector<double>& heat = history["jet_internal_energy"];
  auto at = [&](double t) {
    std::size_t k = 0;
    while (k + 1 < time.size() && time[k + 1] <= t) ++k;
    return heat[k];
  };
  const double steady = (at(t1) - at(t0)) / (flux * (t1 - t0));
  const double brought = flux * std::min(time.back() - t_hit, len / v);
  const double whole = heat.back() / brought;
  std::printf("jet heat: %.2f %% of the kinetic energy brought in the steady phase, %.2f %% over the run\n",
              100 * steady, 100 * whole);
  EXPECT_LE(steady, kMaxHeat);
  EXPECT_LE(whole, kMaxHeat);
}

INSTANTIATE_TEST_SUITE_P(Stability, LowViscosityJetOnPlate, ::testing::Values(300, 600),
                         [](const ::testing::TestParamInfo<int>& p) { return "At" + std::to_string(p.param) + "MetresPerSecond"; });

}  // namespace
}  // namespace awj::system_test
