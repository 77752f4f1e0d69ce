// Wall clearance through the command line: a robot near a wall of
// a DEM container holding one explicit bead (no bed to pour: fast). The swim
// summary reports the closest approach and warns under 5 bead diameters; the
// dem plugin refuses a start within 1 bead diameter of a wall and warns
// before the run when the planned travel at no slip would come within 8.
// The per-cycle speed and efficiency arrays come with their standard error.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace {

using scincus::test::json_number;
using scincus::test::read_text;

constexpr double kPd = 0.01174;  // mean of the 11.62/11.86 mm mix

struct ClearanceRun {
  int exit_code = -1;
  std::string output, summary;
};

// The study's robot, straight along +x, centred at (x, 0.2, 0.2) in a
// 1.0 x 0.4 m box; `extra` adds YAML sections (a gait).
ClearanceRun run_near_wall(double x, const std::string& extra, const std::string& args, double duration_s = 0.01) {
  const std::string dir = scincus::test::make_temp_dir("wall_clearance");
  char robot[160];
  std::snprintf(robot, sizeof robot, "robot: {type: segmented, segments: 7, motion: fixed_depth, center_m: [%.17g, 0.2, 0.2]}\n", x);
  scincus::test::write_text(dir + "/s.yaml",
                            "name: wall_clearance\n"
                            "world: {dt_s: 2.0e-5, duration_s: " + std::to_string(duration_s) +
                                ", gravity_m_s2: [0, 0, 0]}\n" + robot + extra +
                                "contacts:\n"
                                "  dem:\n"
                                "    units: m\n"
                                "    container: [1.0, 0.4, 0]\n"
                                "    diameters_m: [0.01162, 0.01186]\n"
                                "    particles:\n"
                                "      - {position_m: [0.9, 0.35, 0.3], diameter_m: 0.01174}\n"
                                "sensors: {swim_summary: {rate_hz: 0}}\n");
  auto r = scincus::test::run_scincus("run " + dir + "/s.yaml --out " + dir + "/out " + args);
  ClearanceRun out;
  out.exit_code = r.exit_code;
  out.output = r.output;
  out.summary = read_text(dir + "/out/summary.json");
  return out;
}

TEST(WallClearance, RobotNearTheFrontWallIsMeasuredAndWarned) {
  // Nose (front disc) at 0.71 + 0.24 + 0.014 = 0.964 m: 0.036 m = 3.07 PD from the wall at 1 m.
  ClearanceRun r = run_near_wall(0.71, "", "--quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(json_number(r.summary, "min_wall_clearance_m"), 0.036, 1e-6) << r.summary;
  EXPECT_NEAR(json_number(r.summary, "min_wall_clearance_pd"), 0.036 / kPd, 1e-4);
  EXPECT_NE(r.summary.find("\"min_wall_clearance_wall\": \"x_max\""), std::string::npos) << r.summary;
  EXPECT_NE(r.summary.find("\"min_wall_clearance_by_wall_m\": ["), std::string::npos);
  EXPECT_NE(r.summary.find("\"warnings\": [\"swim_summary: the robot came within"), std::string::npos) << r.summary;
  EXPECT_NE(r.output.find("swim_summary: warning: the robot came within 0.036 m"), std::string::npos) << r.output;
}

TEST(WallClearance, RobotFarFromEveryWallHasNoWarning) {
  // Tail at 0.35 - 0.254 = 0.096 m, nose 0.396 m from the walls; sides 0.186 m; floor 0.173 m.
  ClearanceRun r = run_near_wall(0.35, "", "--quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(json_number(r.summary, "min_wall_clearance_m"), 0.096, 1e-6) << r.summary;
  EXPECT_NE(r.summary.find("\"min_wall_clearance_wall\": \"x_min\""), std::string::npos) << r.summary;
  EXPECT_EQ(r.summary.find("\"warnings\""), std::string::npos) << r.summary;
}

TEST(WallClearance, StartWithinOneBeadDiameterOfAWallIsRefused) {
  // Nose 5 mm from the wall: inside the container, but closer than 1 PD.
  ClearanceRun r = run_near_wall(1.0 - 0.254 - 0.005, "", "--quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("contacts.dem.container"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("x_max wall, closer than 1 bead diameter"), std::string::npos) << r.output;
}

TEST(WallClearance, TravelAtNoSlipNearTheFrontWallIsWarnedBeforeTheRun) {
  // 2.95 s of a 1 Hz wave at no slip carries the nose about 1.06 m: past the wall.
  // The warning comes before the first step; --stop-at ends the run at once.
  // The gait starts after 0.05 s, as in the swim scenes (the bed settles around the body first).
  const std::string gait = "gait: {type: traveling_wave, frequency_hz: 1.0, A_over_lambda: 0.2, start_s: 0.05}\n";
  ClearanceRun r = run_near_wall(0.35, gait, "--quiet --stop-at 1e-4", 3.0);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("dem: warning: contacts.dem.container: at no slip"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("past the x_max wall, under 8 bead diameters"), std::string::npos) << r.output;
  EXPECT_NE(r.summary.find("\"warnings\": [\"contacts.dem.container: at no slip"), std::string::npos)
      << r.summary;
  // A short run of the same gait fits: no warning.
  ClearanceRun ok = run_near_wall(0.35, gait, "--quiet --stop-at 1e-4", 0.2);
  EXPECT_EQ(ok.exit_code, 3) << ok.output;
  EXPECT_EQ(ok.output.find("warning"), std::string::npos) << ok.output;
}

// The robot in empty space (no contacts): the swim summary's per-cycle
// arrays and their standard error; no bed, so no clearance keys.
TEST(WallClearance, PerCycleValuesWithoutABedAndNoClearanceKeys) {
  const std::string dir = scincus::test::make_temp_dir("per_cycle");
  scincus::test::write_text(dir + "/s.yaml",
                            "world: {dt_s: 5.0e-3, duration_s: 4.0, gravity_m_s2: [0, 0, 0]}\n"
                            "robot: {type: segmented, segments: 5, motion: fixed_depth}\n"
                            "gait: {type: traveling_wave, frequency_hz: 1.0}\n"
                            "sensors: {swim_summary: {}, joint_torque: {}}\n");
  auto r = scincus::test::run_scincus("run " + dir + "/s.yaml --quiet --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string s = read_text(dir + "/out/summary.json");
  EXPECT_EQ(json_number(s, "measured_cycles"), 3);
  auto count = [&](const std::string& key) {
    const auto p = s.find("\"" + key + "\": [");
    if (p == std::string::npos) return -1;
    const auto e = s.find(']', p);
    int n = 1;
    for (auto i = p; i < e; ++i) n += s[i] == ',';
    return n;
  };
  EXPECT_EQ(count("forward_speed_per_cycle_m_s"), 3) << s;
  EXPECT_EQ(count("wave_efficiency_per_cycle"), 3) << s;
  EXPECT_TRUE(std::isfinite(json_number(s, "forward_speed_se_m_s"))) << s;
  EXPECT_TRUE(std::isfinite(json_number(s, "wave_efficiency_se"))) << s;
  EXPECT_EQ(count("joint_torque_amplitude_N_m"), 4) << s;
  EXPECT_EQ(count("joint_torque_ripple_N_m"), 4) << s;
  EXPECT_EQ(s.find("min_wall_clearance"), std::string::npos) << s;
  EXPECT_EQ(s.find("\"warnings\""), std::string::npos) << s;
}

}  // namespace
