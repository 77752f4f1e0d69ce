// Swimming in the bed on the reduced scenes, shrunk further for CI
// with --set: a 0.7 x 0.24 m bed, 0.12 m deep, of 2 cm beads (about 2,900 particles), the
// study's robot, f = 2 Hz. The physics and the code path are those of the
// reduced and full scenes; only the bed is coarser.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace {

using scincus::test::json_number;
using scincus::test::read_text;
using scincus::test::run_scincus;
using scincus::test::source_path;

const std::string kMiniBed =
    " --set contacts.dem.diameters_m=[0.0200,0.0204] --set contacts.dem.container=[0.7,0.24,0]"
    " --set fill_m=0.12 --set world.dt_s=4.0e-5 --set frequency_hz=2 --set cycles=2"
    " --set contacts.dem.settle_min_s=0.2 --set contacts.dem.settle_max_s=1.5";

struct SwimRun {
  int exit_code = -1;
  std::string output, dir, summary;
};

SwimRun swim(const std::string& scene, const std::string& extra) {
  SwimRun r;
  r.dir = scincus::test::make_temp_dir("swim");
  auto res = run_scincus("run " + source_path(scene) + " --quiet --out " + r.dir + kMiniBed + extra);
  r.exit_code = res.exit_code;
  r.output = res.output;
  r.summary = read_text(r.dir + "/summary.json");
  return r;
}

const std::string kBuriedAt = " --set robot.center_m=[0.3,0.12,0.063]";  // top 3 cm below the 0.12 m surface

TEST(Swim, BuriedRobotSwimsTowardItsHeadAndTracksItsJoints) {
  SwimRun r = swim("scenes/subsurface_swim_reduced.yaml", kBuriedAt);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  double v = json_number(r.summary, "forward_speed_m_s");
  double eta = json_number(r.summary, "wave_efficiency");
  EXPECT_GT(v, 0.0) << r.summary;
  EXPECT_GT(eta, 0.0);
  EXPECT_LT(eta, 1.0);
  EXPECT_LT(json_number(r.summary, "joint_tracking_rms_deg"), 2.0);
  EXPECT_GT(json_number(r.summary, "max_joint_torque_N_m"), 0.0);
  EXPECT_GT(json_number(r.summary, "particles"), 1000);
  EXPECT_GT(json_number(r.summary, "particle_steps_per_s"), 0);
  // The cycle-averaged centre of mass advances: x at the end of each whole
  // cycle after the start-up one exceeds x at its start.
  auto cols = scincus::test::read_csv_columns(r.dir + "/series/com_tracker.csv");
  ASSERT_GT(cols[0].size(), 10u);
  auto x_at = [&](double t) {
    size_t i = 0;
    while (i + 1 < cols[0].size() && cols[0][i] < t) ++i;
    return cols[1][i];
  };
  const double start = 0.05 + 0.5;  // relax_s + the start-up cycle at 2 Hz
  EXPECT_GT(x_at(start + 0.5), x_at(start));
  // The summary's speed and efficiency from the centre-of-mass series itself
  // (sampled at 100 Hz: the window's ends, 0.55 and 1.05 s, are samples).
  const double v_series = (x_at(start + 0.5) - x_at(start)) / 0.5;
  EXPECT_NEAR(v, v_series, 1e-6 + 1e-3 * std::fabs(v_series)) << r.summary;
  const double lambda = json_number(r.summary, "wavelength_m");
  EXPECT_NEAR(lambda, 0.3595, 0.01) << "the body wave of the study's gait";
  EXPECT_NEAR(eta, v_series / (2.0 * lambda), 1e-3 * eta);
}

TEST(Swim, SurfaceStartStaysOnTopWithinItsHeight) {
  SwimRun r = swim("scenes/surface_swim_reduced.yaml", " --set robot.center_m=[0.3,0.12,0.148]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  double surface = json_number(r.summary, "bed_surface_z_m");
  ASSERT_TRUE(std::isfinite(surface)) << r.summary;
  auto cols = scincus::test::read_csv_columns(r.dir + "/series/com_tracker.csv");
  double lowest = 1e9;
  for (double z : cols[3]) lowest = std::min(lowest, z);
  // The body (0.054 m tall) may sink into the bed, but not below it.
  EXPECT_GT(lowest, surface - 0.5 * 0.054) << "lowest centre " << lowest << " surface " << surface;
  // Over whole cycles the body neither rises nor sinks on average: the bed
  // carries its weight (0.83 kg, the scene's robot).
  const double weight_N = 0.83 * 9.81;
  EXPECT_NEAR(json_number(r.summary, "mean_lift_N"), weight_N, 0.1 * weight_N) << r.summary;
}

TEST(Swim, BuriedRobotThroughTheContainerWallIsAClearError) {
  SwimRun r = swim("scenes/subsurface_swim_reduced.yaml", " --set robot.center_m=[0.1,0.12,0.063]");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("outside the container"), std::string::npos) << r.output;
}

TEST(Swim, ResumedSwimEqualsUninterruptedBitForBit) {
  // One cycle at 2 Hz after the bed relaxed; cut at 0.33 s (mid-cycle), resumed.
  const std::string extra = kBuriedAt + " --set cycles=1";
  SwimRun whole = swim("scenes/subsurface_swim_reduced.yaml", extra);
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  SwimRun split = swim("scenes/subsurface_swim_reduced.yaml", extra + " --checkpoint-every 0.1 --stop-at 0.33");
  ASSERT_EQ(split.exit_code, 3) << split.output;
  auto r = run_scincus("run --resume " + split.dir + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s : {"com_tracker", "joint_torque", "swim_summary", "markers"}) {
    const std::string x = read_text(whole.dir + "/series/" + s + ".csv");
    EXPECT_GT(x.size(), 1000u) << s;
    EXPECT_TRUE(x == read_text(split.dir + "/series/" + s + ".csv")) << s << " differs";
  }
  EXPECT_EQ(scincus::test::summary_without_machine_figures(whole.summary),
            scincus::test::summary_without_machine_figures(read_text(split.dir + "/summary.json")));
}

TEST(Swim, TwoThreadsAgreeWithOneToRoundOffThenStatistically) {
  // The same bed (the thread count is not part of the bed's key) swum on 1
  // and on 2 threads (particles_per_thread 500: the mini bed really splits).
  // The sums over threads run in another order, so the two runs agree to
  // round-off at first; the bed's contacts then amplify that difference
  // (measured: 0 up to 0.19 s, 1e-10 m at 0.29 s, 2e-5 m at 0.39 s,
  // 1.7e-3 m at 0.55 s) and after it the runs agree only statistically
  // (measured: net displacement 1.6% apart, torque fundamentals 1.3%).
  const std::string extra = kBuriedAt + " --set cycles=1 --set contacts.dem.particles_per_thread=500";
  SwimRun one = swim("scenes/subsurface_swim_reduced.yaml", extra + " --threads 1");
  SwimRun two = swim("scenes/subsurface_swim_reduced.yaml", extra + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_EQ(json_number(one.summary, "dem_threads"), 1);
  EXPECT_EQ(json_number(two.summary, "dem_threads"), 2);
  const auto a = scincus::test::read_csv_columns(one.dir + "/series/com_tracker.csv");
  const auto b = scincus::test::read_csv_columns(two.dir + "/series/com_tracker.csv");
  ASSERT_EQ(a[0].size(), b[0].size());
  for (size_t i = 0; i < a[0].size() && a[0][i] <= 0.2; ++i) {
    EXPECT_NEAR(a[1][i], b[1][i], 1e-9) << "x at t = " << a[0][i];
    EXPECT_NEAR(a[2][i], b[2][i], 1e-9) << "y at t = " << a[0][i];
  }
  const double d1 = json_number(one.summary, "net_displacement_body_lengths");
  const double d2 = json_number(two.summary, "net_displacement_body_lengths");
  EXPECT_NEAR(d2, d1, 0.05 * d1);
  const auto t1 = scincus::test::json_array(one.summary, "joint_torque_amplitude_N_m");
  const auto t2 = scincus::test::json_array(two.summary, "joint_torque_amplitude_N_m");
  ASSERT_EQ(t1.size(), t2.size());
  for (size_t j = 0; j < t1.size(); ++j) EXPECT_NEAR(t2[j], t1[j], 0.05 * t1[j]) << "joint " << j + 1;
}

}  // namespace
