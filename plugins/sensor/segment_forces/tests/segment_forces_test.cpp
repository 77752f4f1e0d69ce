// The segment_forces sensor on the RFT swim (forces from the rft contact
// plugin): its summary equals the averages recomputed from its own
// every-step series over the swim summary's window, and the robot totals are
// the sums over the segments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "test_util.h"

using namespace scincus::test;

TEST(SegmentForces, SummaryIsTheWindowAverageOfItsSeries) {
  const std::string dir = make_temp_dir("segforces");
  const std::string scene = dir + "/scene.yaml";
  write_text(scene,
             "name: segment_forces_rft\n"
             "world: {dt_s: 1.0e-3, duration_s: 3.0}\n"
             "robot: {type: segmented, segments: 7, motion: fixed_depth, center_m: [0, 0, 0.0739]}\n"
             "gait: {type: traveling_wave, frequency_hz: 1.0, A_over_lambda: 0.2}\n"
             "contacts:\n"
             "  rft: {medium: " + source_path("media/study_beads_rft.yaml") +
             ", law: plane, surface_z_m: 0.14088}\n"
             "sensors:\n"
             "  swim_summary: {rate_hz: 200}\n"
             "  segment_forces: {rate_hz: 0}\n");
  const CommandResult r = run_scincus("run '" + scene + "' --out '" + dir + "/run' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = read_text(dir + "/run/summary.json");
  const std::vector<double> along = json_array(summary, "segment_force_along_N");
  const std::vector<double> across = json_array(summary, "segment_force_across_abs_N");
  ASSERT_EQ(along.size(), 7u) << summary;
  ASSERT_EQ(across.size(), 7u);
  std::vector<std::string> names;
  const auto cols = read_csv_columns(dir + "/run/series/segment_forces.csv", &names);
  ASSERT_EQ(names.size(), 36u);  // t, 7 x (along, across), 7 x (v_along, v_across, yaw rate)
  const std::vector<double> speed_along = json_array(summary, "segment_speed_along_abs_m_s");
  const std::vector<double> speed_across = json_array(summary, "segment_speed_across_abs_m_s");
  ASSERT_EQ(speed_along.size(), 7u);
  ASSERT_EQ(speed_across.size(), 7u);
  // measured window: after the start-up cycle, [1 s, 3 s]
  for (int s = 0; s < 7; ++s) {
    ASSERT_EQ(names[15 + 3 * s], "v_along_m_s_" + std::to_string(s + 1));
    double sa = 0, sx = 0, va = 0, vx = 0, yaw_abs = 0;
    int n = 0;
    for (std::size_t k = 0; k < cols[0].size(); ++k) {
      if (cols[0][k] < 1.0 - 1e-9 || cols[0][k] > 3.0 + 1e-9) continue;
      sa += cols[1 + 2 * s][k];
      sx += std::fabs(cols[2 + 2 * s][k]);
      va += std::fabs(cols[15 + 3 * s][k]);
      vx += std::fabs(cols[16 + 3 * s][k]);
      yaw_abs += std::fabs(cols[17 + 3 * s][k]);
      ++n;
    }
    EXPECT_NEAR(speed_along[s], va / n, 1e-6 * (1 + speed_along[s]));
    EXPECT_NEAR(speed_across[s], vx / n, 1e-6 * (1 + speed_across[s]));
    EXPECT_GT(yaw_abs / n, 0.1);  // the segments turn back and forth (rad/s)
    ASSERT_GT(n, 1900);
    EXPECT_NEAR(along[s], sa / n, 1e-6 * (1 + std::fabs(along[s])));
    EXPECT_NEAR(across[s], sx / n, 1e-6 * (1 + across[s]));
    EXPECT_GT(across[s], 0.0);
  }
  double total = 0;
  for (double a : along) total += a;
  EXPECT_NEAR(json_number(summary, "robot_force_along_N"), total, 1e-9 * (1 + std::fabs(total)));
}
