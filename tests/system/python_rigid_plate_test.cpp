// participants/rigid_plate.py, a surface participant written from
// docs/protocol.md alone, takes the place of fem_solver under the real
// sph_solver on cases/jet_on_plate (ended once the steady part is over): the
// steady normal force the plate records equals the jet's momentum flux, and
// it is, window by window, the force the coupler sent.
//
// Reference: steady momentum balance of a jet turned 90 degrees by a flat wall,
// F = m_dot v = rho A v^2, exact for steady flow whatever the wall's stiffness
// (a rigid wall included). Tolerance: 3 %, the bound set for a second
// implementation of the surface role (JetOnPlate's is 5 %).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "protocol/case_file.hpp"
#include "python_participant.hpp"

namespace awj::system_test {
namespace {

constexpr double kTolerance = 0.03;

TEST(PythonRigidPlate, UnderTheSphSolverTheSteadyNormalForceEqualsMomentumFluxRhoAV2) {
  const std::string original = source_path("cases/jet_on_plate.textproto");
  const cases::Case c = protocol::load_case(original);
  const auto& jet = c.sph().jet(0);
  const double rho = c.sph().water().eos().rho0(), d = jet.diameter(), v = jet.speed(), len = jet.length();
  const double expected = rho * M_PI * d * d / 4 * v * v;
  // The steady state, as in JetOnPlate: from a few diameters' travel after
  // the tip touches the plate (top face z = 0) until the tail arrives.
  const double t_hit = (jet.tip().z() - jet.spacing() / 2) / v;
  const double t0 = t_hit + 4 * d / v, t1 = t_hit + len / v - 2 * d / v;
  ASSERT_LT(t1, c.end_time());

  // The same case, ended 1 us after the steady part.
  const std::string out = fresh_out_dir("python_rigid_plate");
  const std::string case_file = out + "/jet_on_plate_short.textproto";
  char end[64];
  std::snprintf(end, sizeof end, "end_time: %.17g", t1 + 1e-6);
  std::ofstream(case_file) << std::regex_replace(read_text(original), std::regex("(^|\n)end_time:[^\n]*"), "$1" + std::string(end));
  ASSERT_EQ(protocol::load_case(case_file).end_time(), t1 + 1e-6);

  const PythonRun r = run_with_python_participant(case_file, out, 25410, "coupler,sph_solver", "rigid_plate.py");
  ASSERT_EQ(r.coupled.exit_code, 0) << r.coupled.output << r.participant.output;
  ASSERT_EQ(r.participant.exit_code, 0) << r.participant.output;

  auto plate = read_csv(out + "/rigid_plate_force.csv");
  std::vector<double> dt;
  for (std::size_t i = 0; i < plate["window_end"].size(); ++i)
    dt.push_back(plate["window_end"][i] - plate["window_start"][i]);
  // force_z is the force on the plate, pushed toward -z.
  const double f = -window_average(plate["window_start"], dt, plate["force_z"], t0, t1);
  std::printf("rigid plate: steady normal force %.4f N over [%.3g, %.3g] s, rho A v^2 = %.4f N, error %.2f %%\n", f,
              t0, t1, expected, 100 * (f / expected - 1));
  EXPECT_NEAR(f, expected, kTolerance * expected);

  // What the plate recorded is what the coupler sent, window by window (up
  // to the order of the sum over the nodes), and the coupler's guard saw no
  // particle get through the rigid plate either.
  auto h = read_csv(out + "/coupler_history.csv");
  ASSERT_EQ(h["force_z"].size(), plate["force_z"].size());
  for (std::size_t i = 0; i < h["force_z"].size(); ++i) {
    ASSERT_NEAR(plate["force_z"][i], h["force_z"][i], 1e-12 * expected) << "window " << i;
    ASSERT_EQ(h["particles_behind"][i], 0.0) << "window " << i;
  }
  // The plate's Goodbye reached the coupler.
  EXPECT_EQ(read_text(out + "/participants/rigid_plate_summary.json"), read_text(out + "/rigid_plate_summary.json"));
}

// The Python participants do not write checkpoints and say so by leaving
// the capability out (docs/protocol.md, "Checkpoint and restart"): a case
// that asks for checkpoints refuses the plate at once, naming why, and the
// run ends for all instead of dying at its first checkpoint.
TEST(PythonRigidPlate, ACaseWithCheckpointsRefusesThePlateWhichCannotWriteThem) {
  const std::string out = fresh_out_dir("python_rigid_plate_checkpoint");
  const std::string case_file = out + "/jet_on_plate_checkpoints.textproto";
  std::ofstream(case_file) << std::regex_replace(read_text(source_path("cases/jet_on_plate.textproto")),
                                                 std::regex("(^|\n)coupling \\{"),
                                                 "$1coupling {\n  checkpoint { every_windows: 10 }");
  ASSERT_TRUE(protocol::load_case(case_file).coupling().has_checkpoint());
  const PythonRun r = run_with_python_participant(case_file, out, 25411, "coupler,sph_solver", "rigid_plate.py");
  EXPECT_NE(r.coupled.exit_code, 0) << r.coupled.output;
  EXPECT_NE(r.participant.exit_code, 0) << r.participant.output;
  const std::string log = read_text(out + "/coupler.log");
  EXPECT_NE(log.find("cannot write checkpoints"), std::string::npos) << log;
  EXPECT_NE(r.participant.output.find("checkpoint"), std::string::npos) << r.participant.output;
}

}  // namespace
}  // namespace awj::system_test
