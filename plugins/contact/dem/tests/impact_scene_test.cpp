// The impact scene runs from the command line, as a user types it, on a bed
// reduced further for CI (20 x 20 PD, 12 PD deep: about 5,800 beads).
#include <gtest/gtest.h>

#include "test_util.h"

namespace {

TEST(ImpactScene, RunsAtOnePointFourMetresPerSecondAndReportsPeakAndDepth) {
  std::string dir = scincus::test::make_temp_dir("impact");
  auto r = scincus::test::run_scincus(
      "run " + scincus::test::source_path("scenes/impact_sphere.yaml") + " --quiet --out " + dir +
      " --set impact_speed_m_s=1.4 --set bed_length_pd=20 --set bed_width_pd=20 --set fill_pd=12"
      " --set duration_s=0.02 --set contacts.dem.cache_dir=" + dir + "/cache");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string summary = scincus::test::read_text(dir + "/summary.json");
  double peak = scincus::test::json_number(summary, "peak_acceleration_g");
  double depth = scincus::test::json_number(summary, "penetration_depth_m");
  // A 385 g sphere at 1.4 m/s into 6 mm beads: a few g, and it goes in.
  EXPECT_GT(peak, 0.5) << summary;
  EXPECT_LT(peak, 50.0) << summary;
  EXPECT_GT(depth, 0.0) << summary;
  EXPECT_LT(depth, 0.0635) << summary;
  EXPECT_GT(scincus::test::json_number(summary, "particles"), 3000);
  EXPECT_EQ(scincus::test::csv_header(dir + "/series/accelerometer.csv").rfind("t_s,", 0), 0u);
}

}  // namespace
