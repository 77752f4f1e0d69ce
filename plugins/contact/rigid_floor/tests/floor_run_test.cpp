// End to end on the rigid floor: the scenes run, the outputs have their
// contract, joints track, the resolved scene reruns identically, failures exit 3.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace {

using scincus::test::json_number;
using scincus::test::read_text;
using scincus::test::run_scincus;
using scincus::test::source_path;

struct FloorRun {
  std::string dir;
  std::string summary;
};

FloorRun run_floor(const std::string& scene, const std::string& sets) {
  FloorRun r;
  r.dir = scincus::test::make_temp_dir("floor");
  auto res = run_scincus("run " + source_path(scene) + " --quiet --out " + r.dir + " " + sets);
  EXPECT_EQ(res.exit_code, 0) << res.output;
  r.summary = read_text(r.dir + "/summary.json");
  return r;
}

TEST(FloorRun, SummaryAndSeriesFollowTheContract) {
  FloorRun r = run_floor("scenes/rigid_floor_isotropic.yaml", "--set cycles=2");
  for (const char* key : {"scincus_version", "scene", "sim_time_s", "steps", "wall_s", "forward_speed_m_s",
                          "wavelength_m", "wave_speed_m_s", "wave_efficiency", "body_lengths_per_cycle",
                          "max_joint_torque_N_m", "joint_torque_amplitude_N_m"})
    EXPECT_NE(r.summary.find(std::string("\"") + key + "\":"), std::string::npos) << key;
  EXPECT_NE(r.summary.find("\"scene\": \"rigid_floor_isotropic\""), std::string::npos);
  EXPECT_NEAR(json_number(r.summary, "sim_time_s"), 4.0, 1e-9);
  EXPECT_EQ(json_number(r.summary, "steps"), 4000);
  EXPECT_EQ(scincus::test::csv_header(r.dir + "/series/com_tracker.csv"), "t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s");
  EXPECT_EQ(scincus::test::csv_header(r.dir + "/series/markers.csv"),
            "t_s,head_x_m,head_y_m,head_z_m,tail_x_m,tail_y_m,tail_z_m");
  EXPECT_EQ(scincus::test::csv_header(r.dir + "/series/joint_torque.csv").rfind("t_s,angle_rad_1,target_rad_1,torque_N_m_1,angle_rad_2,", 0), 0u);
  auto cols = scincus::test::read_csv_columns(r.dir + "/series/com_tracker.csv");
  ASSERT_EQ(cols.size(), 7u);
  EXPECT_EQ(cols[0].size(), 401u);  // t = 0 and every 10 ms for 4 s
  EXPECT_NEAR(cols[0].back(), 4.0, 1e-9);
  EXPECT_TRUE(scincus::test::file_exists(r.dir + "/scene.resolved.yaml"));
}

TEST(FloorRun, JointsTrackTheGaitWithinOneDegree) {
  for (const char* scene : {"scenes/rigid_floor_isotropic.yaml", "scenes/rigid_floor_anisotropic.yaml"}) {
    FloorRun r = run_floor(scene, "--set cycles=2");
    double rms = json_number(r.summary, "joint_tracking_rms_deg");
    EXPECT_LT(rms, 1.0) << scene;
    EXPECT_GT(rms, 0.0) << scene;  // a motor never tracks exactly
    // Independently of the sensor's own figure: angle against target in the series.
    auto cols = scincus::test::read_csv_columns(r.dir + "/series/joint_torque.csv");
    double sum = 0;
    size_t n = 0;
    for (size_t j = 1; j + 2 < cols.size(); j += 3)
      for (size_t k = 0; k < cols[j].size(); ++k, ++n) sum += std::pow(cols[j][k] - cols[j + 1][k], 2);
    const double series_rms_deg = std::sqrt(sum / n) * 180 / M_PI;
    EXPECT_LT(series_rms_deg, 1.0);
    // the sensor's figure (every step) is the series' (every 10 ms) up to the sampling
    EXPECT_NEAR(series_rms_deg, rms, 0.25 * rms) << scene;
    // The gait is really moving the joints (about beta0 ~ 0.9 rad at N = 7).
    double peak = 0;
    for (double a : cols[1]) peak = std::max(peak, std::fabs(a));
    EXPECT_GT(peak, 0.5);
  }
}

TEST(FloorRun, AnisotropicFloorSwimsForwardWithEfficiencyBelowOne) {
  FloorRun r = run_floor("scenes/rigid_floor_anisotropic.yaml", "--set cycles=3");
  double v = json_number(r.summary, "forward_speed_m_s");
  double eta = json_number(r.summary, "wave_efficiency");
  EXPECT_GT(v, 0.0);
  EXPECT_GT(eta, 0.0);
  EXPECT_LT(eta, 1.0);
  // The body's measured wave matches the calibrated one: lambda from the
  // prescribed shape is about 0.36 m for L = 0.48 m at A/lambda = 0.2.
  EXPECT_NEAR(json_number(r.summary, "wavelength_m"), 0.36, 0.02);
  EXPECT_NEAR(json_number(r.summary, "wave_speed_m_s"), 0.5 * json_number(r.summary, "wavelength_m"), 1e-12);
}

TEST(FloorRun, ResolvedSceneRerunsIdentically) {
  FloorRun first = run_floor("scenes/rigid_floor_anisotropic.yaml", "--set cycles=2 --set friction=0.4");
  std::string second_dir = scincus::test::make_temp_dir("rerun");
  auto res = run_scincus("run " + first.dir + "/scene.resolved.yaml --quiet --out " + second_dir);
  ASSERT_EQ(res.exit_code, 0) << res.output;
  for (const char* s : {"com_tracker", "markers", "joint_torque", "swim_summary"}) {
    std::string a = read_text(first.dir + "/series/" + s + ".csv");
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, read_text(second_dir + "/series/" + s + ".csv")) << s;
  }
  EXPECT_EQ(read_text(first.dir + "/scene.resolved.yaml"), read_text(second_dir + "/scene.resolved.yaml"));
  EXPECT_NE(read_text(first.dir + "/scene.resolved.yaml").find("friction: 0.4"), std::string::npos);
}

TEST(FloorRun, BodyLeavingTheDomainExits3AndKeepsOutputs) {
  std::string dir = scincus::test::make_temp_dir("fall");
  // No floor: the robot falls out of a domain whose floor is 5 cm down.
  auto res = run_scincus("run " + source_path("scenes/rigid_floor_isotropic.yaml") + " --quiet --out " + dir +
                         " --set world.domain_min_m=[-10,-10,-0.05] --set contacts.rigid_floor.height_m=-1");
  EXPECT_EQ(res.exit_code, 3) << res.output;
  EXPECT_NE(res.output.find("left the domain"), std::string::npos) << res.output;
  std::string summary = read_text(dir + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("left the domain"), std::string::npos);
  auto cols = scincus::test::read_csv_columns(dir + "/series/com_tracker.csv");
  ASSERT_FALSE(cols.empty());
  EXPECT_GT(cols[0].size(), 5u);  // what was computed before the failure is kept
}

class TestPluginRun : public ::testing::Test {
 protected:
  std::string scene(const std::string& contact) {
    std::string dir = scincus::test::make_temp_dir("nan");
    scincus::test::write_text(dir + "/s.yaml", "world: {dt_s: 1.0e-3, duration_s: 0.1}\n"
                                               "robot: {type: segmented, segments: 3}\n"
                                               "contacts:\n  rigid_floor: {}\n  " + contact + "\n");
    return dir;
  }
  std::string plugin_path = std::string(" --plugin-path ") + SCINCUS_BINARY_DIR + "/test_plugins/nan_force";
};

TEST_F(TestPluginRun, NanForceStopsTheRunNamingThePlugin) {
  std::string dir = scene("bad_pusher: {type: nan_force, after_s: 0.05}");
  auto res = run_scincus("run " + dir + "/s.yaml --quiet --out " + dir + "/out" + plugin_path);
  EXPECT_EQ(res.exit_code, 3) << res.output;
  EXPECT_NE(res.output.find("contact plugin 'bad_pusher' (nan_force) applied a non-finite force"), std::string::npos)
      << res.output;
  EXPECT_NE(res.output.find("after step 50"), std::string::npos) << res.output;
}

TEST_F(TestPluginRun, TooCoarseStepIsRefusedWithTheLargestSafeStep) {
  std::string dir = scene("limiter: {type: nan_force, after_s: 100, max_dt_s: 2.5e-4}");
  auto res = run_scincus("run " + dir + "/s.yaml --quiet --out " + dir + "/out" + plugin_path);
  EXPECT_EQ(res.exit_code, 2) << res.output;
  EXPECT_NE(res.output.find("world.dt_s: time step 0.001 s is too coarse for contact plugin 'limiter' (nan_force): "
                            "the largest safe step is 0.00025 s"),
            std::string::npos)
      << res.output;
}

}  // namespace
