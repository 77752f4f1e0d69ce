// Every experiment script in scripts/ runs on a tiny variant of its scene
// (passed with --scenes) and writes its CSV and PNG files. The granular
// scenes are stood in for by a rigid-floor scene declaring their parameters,
// so the scripts' logic (sweeps, fits, tables, plots) is exercised in seconds;
// the impact script runs on a tiny bed. Each parameter a script sweeps acts
// in the stand-in (density scales the robot's mass, depth_m its start
// height, mu_pp the floor's anisotropy), so a sweep whose value did not reach
// the scene shows as identical rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "lua_test_util.h"

namespace {

using scincus::test::CommandResult;
using scincus::test::file_exists;
using scincus::test::LuaFixture;
using scincus::test::read_text;

const char* kStandIn = R"(name: tiny_experiment
params:
  frequency_hz: 1.0
  cycles: 2
  A_over_lambda: 0.2
  segments: 5
  mu_pp: 0.08
  mu_bp: 0.27
  density_kg_m3: 1060
  depth_m: 0.0
world:
  dt_s: 2.0e-3
  duration_s: ${cycles / frequency_hz}
robot:
  type: segmented
  segments: ${segments}
  motion: free_heave
  mass_kg: ${0.83 * density_kg_m3 / 1060}
  center_m: [0, 0, "${0.027 + depth_m}"]
gait:
  type: traveling_wave
  frequency_hz: ${frequency_hz}
  A_over_lambda: ${A_over_lambda}
contacts:
  rigid_floor:
    friction: ${mu_bp}
    forward_to_lateral: ${1 - mu_pp}
sensors:
  com_tracker: {rate_hz: 50}
  joint_torque: {rate_hz: 50}
  swim_summary: {rate_hz: 100}
)";

bool is_png(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char b[8] = {};
  f.read(b, 8);
  return f && std::string(b + 1, 3) == "PNG" && static_cast<unsigned char>(b[0]) == 0x89;
}

// A named column of a CSV file (numbers only; rows as written).
std::vector<double> csv_column(const std::string& path, const std::string& name) {
  return scincus::test::read_csv_by_name(path).at(name);
}

size_t csv_rows(const std::string& path) {
  std::string text = read_text(path);
  size_t n = 0;
  for (char c : text) n += c == '\n';
  return n > 0 ? n - 1 : 0;
}

class LuaScripts : public ::testing::Test, public LuaFixture {
 protected:
  void SetUp() override { scincus::test::write_text(dir + "/standin.yaml", kStandIn); }
  CommandResult run(const std::string& name, const std::string& args) {
    return scincus::test::run_command("cd '" + dir + "' && " + std::string(SCINCUS_EXE) + " script " +
                                      scincus::test::source_path("scripts/" + name + ".lua") + " --quiet --out out/" +
                                      name + " " + args);
  }
  void expect_outputs(const std::string& name, const std::vector<std::string>& pngs, const std::string& csv,
                      size_t rows) {
    for (const auto& p : pngs) EXPECT_TRUE(is_png(dir + "/out/" + name + "/" + p)) << name << ": " << p;
    EXPECT_EQ(csv_rows(dir + "/out/" + name + "/" + csv), rows) << read_text(dir + "/out/" + name + "/" + csv);
  }
};

TEST_F(LuaScripts, SpeedVsFrequency) {
  CommandResult r = run("speed_vs_frequency", "--scenes standin.yaml,standin.yaml --values 1,2,3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("eta (slope of v_x/lambda against f) = "), std::string::npos) << r.output;
  expect_outputs("speed_vs_frequency", {"speed_vs_frequency.png", "eta_fit.png"}, "speed_vs_frequency.csv", 6);
  // The fit in the JSON is the least-squares slope of v/lambda against f
  // over the first medium's rows, recomputed here from the CSV.
  const std::string csv = dir + "/out/speed_vs_frequency/speed_vs_frequency.csv";
  const auto f = csv_column(csv, "frequency_hz"), v = csv_column(csv, "forward_speed_m_s"),
             lambda = csv_column(csv, "wavelength_m");
  ASSERT_EQ(f.size(), 6u);
  double sf = 0, sy = 0, sff = 0, sfy = 0;
  for (int i = 0; i < 3; ++i) {
    const double y = v[i] / lambda[i];
    sf += f[i], sy += y, sff += f[i] * f[i], sfy += f[i] * y;
  }
  const double slope = (3 * sfy - sf * sy) / (3 * sff - sf * sf);
  const std::string json = read_text(dir + "/out/speed_vs_frequency/speed_vs_frequency.json");
  EXPECT_NEAR(scincus::test::json_number(json, "slope"), slope, 1e-9 * std::max(1.0, std::fabs(slope))) << json;
  EXPECT_NE(json.find("\"slope_se\""), std::string::npos);
}

TEST_F(LuaScripts, DensitySweep) {
  CommandResult r = run("density_sweep", "--scenes standin.yaml --values 1060,2500 --freqs 1,2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_outputs("density_sweep", {"density_sweep.png"}, "density_sweep.csv", 4);
  // On a Coulomb floor with prescribed joint angles the speed does not
  // depend on the mass, and every force (so the joint torque) scales with it:
  // the stand-in's mass follows the density.
  const std::string csv = dir + "/out/density_sweep/density_sweep.csv";
  const auto v = csv_column(csv, "forward_speed_m_s"), torque = csv_column(csv, "max_joint_torque_N_m");
  ASSERT_EQ(v.size(), 4u);
  for (int i = 0; i < 2; ++i) {  // rows: (1060, f1), (1060, f2), (2500, f1), (2500, f2)
    EXPECT_NEAR(v[i + 2], v[i], 1e-9);
    EXPECT_NEAR(torque[i + 2] / torque[i], 2500.0 / 1060.0, 0.01 * 2500.0 / 1060.0);
  }
}

TEST_F(LuaScripts, FrictionSweep) {
  CommandResult r = run("friction_sweep", "--scenes standin.yaml --mu-pp 0,0.3 --mu-bp 0.2,0.5 --set frequency_hz=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_outputs("friction_sweep", {"friction_sweep.png"}, "friction_sweep.csv", 4);
  // mu_bp is the stand-in's floor friction: its two runs differ, the held mu_pp is the scene's.
  EXPECT_NE(r.output.find(" mu_bp   0.08    0.2 "), std::string::npos) << r.output;
  // Each swept value reached the scene: the two runs of each pair differ.
  const auto v = csv_column(dir + "/out/friction_sweep/friction_sweep.csv", "forward_speed_m_s");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_GT(std::fabs(v[1] - v[0]), 1e-3) << "mu_pp did not change the run";
  EXPECT_GT(std::fabs(v[3] - v[2]), 1e-3) << "mu_bp did not change the run";
}

TEST_F(LuaScripts, SegmentsSweep) {
  // given out of order: the table (and so the plot's line) follows N
  CommandResult r = run("segments_sweep", "--scenes standin.yaml --values 9,5 --set frequency_hz=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_outputs("segments_sweep", {"segments_sweep.png"}, "segments_sweep.csv", 2);
  const std::string csv = read_text(dir + "/out/segments_sweep/segments_sweep.csv");
  const auto second_line = csv.find('\n') + 1;
  EXPECT_EQ(csv.compare(second_line, 2, "5,"), 0) << csv;
}

TEST_F(LuaScripts, Torques) {
  CommandResult r = run("torques", "--scenes standin.yaml --values 1,2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 4 joints x 2 frequencies.
  expect_outputs("torques", {"torques_time.png", "torques_joint.png", "torques_frequency.png"}, "torques.csv", 8);
  EXPECT_EQ(scincus::test::csv_header(dir + "/out/torques/torques_time.csv"),
            "t_s,torque_N_m_1,torque_N_m_2,torque_N_m_3,torque_N_m_4");
}

TEST_F(LuaScripts, SurfaceVsBuried) {
  CommandResult r = run("surface_vs_buried", "--scenes standin.yaml --values 0,0.03 --set frequency_hz=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_outputs("surface_vs_buried", {"surface_vs_buried.png", "surface_vs_buried_eta.png"},
                 "surface_vs_buried.csv", 4);
  // The two depths are two different runs (the stand-in starts higher by depth_m).
  const auto v = csv_column(dir + "/out/surface_vs_buried/surface_vs_buried.csv", "forward_speed_m_s");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_GT(std::fabs(v[1] - v[0]), 1e-3);
  EXPECT_GT(std::fabs(v[3] - v[2]), 1e-3);
}

TEST_F(LuaScripts, RigidFloor) {
  CommandResult r = run("rigid_floor", "--values 1,2 --set cycles=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_outputs("rigid_floor", {"rigid_floor.png"}, "rigid_floor.csv", 4);
}

TEST_F(LuaScripts, LuaGait) {
  CommandResult r = run("lua_gait", "--set cycles=2 --set frequency_hz=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_outputs("lua_gait", {"lua_gait.png"}, "lua_gait.csv", 3);
  EXPECT_NE(r.output.find("largest centre-of-mass x difference 0 m"), std::string::npos) << r.output;
}

TEST_F(LuaScripts, ImpactSweepOnATinyBed) {
  CommandResult r = run("impact_sweep",
                        "--values 1,2 --set bed_length_pd=14 --set bed_width_pd=14 --set fill_pd=5 "
                        "--set duration_s=0.004 --set contacts.dem.particles_per_thread=1 --jobs 2 --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_outputs("impact_sweep", {"impact_peak.png", "impact_depth.png", "impact_acceleration.png"},
                 "impact_sweep.csv", 2);
  // --threads reached each run (the bed reports its thread count; two jobs
  // on two cores would otherwise get one thread each).
  for (const char* run : {"run_001", "run_002"}) {
    const std::string summary = read_text(dir + "/out/impact_sweep/runs/" + std::string(run) + "/summary.json");
    EXPECT_EQ(scincus::test::json_number(summary, "dem_threads"), 2.0) << run;
  }
}

TEST_F(LuaScripts, UnknownArgumentIsAScriptError) {
  CommandResult r = run("density_sweep", "--frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown argument '--frobnicate'"), std::string::npos) << r.output;
}

}  // namespace
