// The impact scene runs from the command line, as a user types it, on a bed
// reduced further for CI (20 x 20 PD, 12 PD deep: about 5,800 beads).
#include <gtest/gtest.h>

#include <string>
#include <vector>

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

  // Momentum: the bed's vertical impulse per unit mass, integrated from the
  // recorded specific force, is the sphere's change of velocity plus what
  // gravity took: int a_z g dt = (vz1 - vz0) + g (t1 - t0).
  const auto cols = scincus::test::read_csv_by_name(dir + "/series/accelerometer.csv");
  const auto &t = cols.at("t_s"), &z = cols.at("z_m"), &vz = cols.at("vz_m_s"), &az = cols.at("az_g");
  ASSERT_GT(t.size(), 100u);
  const double g = 9.81;
  double impulse = 0;
  for (size_t i = 1; i < t.size(); ++i) impulse += 0.5 * (az[i] + az[i - 1]) * g * (t[i] - t[i - 1]);
  const double dv = vz.back() - vz.front(), dt = t.back() - t.front();
  EXPECT_NEAR(impulse, dv + g * dt, 0.02 * (dv + g * dt));
  // Energy: the bed took W = 1/2 (v0^2 - v1^2) + g dz per unit mass over the
  // sphere's descent dz, with a force never above the peak: peak g dz >= W.
  const double dz = z.front() - z.back();
  ASSERT_GT(dz, 0.0);
  const double work_per_kg = 0.5 * (vz.front() * vz.front() - vz.back() * vz.back()) + g * dz;
  EXPECT_GE(peak * g * dz, work_per_kg) << "peak " << peak << " g cannot have stopped the sphere as it did";
  // The sphere slowed down (the bed took more than gravity gave) and went in
  // by the distance it travelled.
  EXPECT_GT(dv, 0.0);
  EXPECT_NEAR(depth - cols.at("depth_m").front(), dz, 1e-9);
}

}  // namespace
