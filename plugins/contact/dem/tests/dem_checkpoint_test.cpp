// Checkpoints of a DEM scene: the impact sphere on a small poured bed, cut
// mid-impact (the neighbour list is rebuilt often then) and resumed, gives the
// uninterrupted run's series and summary bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "test_util.h"

namespace {

using scincus::test::read_text;
using scincus::test::run_scincus;

struct ImpactDirs {
  std::string root, scene_args;
};

ImpactDirs impact_setup(const std::string& tag) {
  ImpactDirs d;
  d.root = scincus::test::make_temp_dir(tag);
  // 14 x 14 PD, 8 PD deep: about 1,500 beads; 0.012 s of impact at 1.4 m/s.
  d.scene_args = scincus::test::source_path("scenes/impact_sphere.yaml") +
                 " --quiet --set impact_speed_m_s=1.4 --set bed_length_pd=14 --set bed_width_pd=14"
                 " --set fill_pd=8 --set duration_s=0.012 --set contacts.dem.settle_min_s=0.1"
                 " --set contacts.dem.cache_dir=" + d.root + "/cache";
  return d;
}

void expect_same_impact(const std::string& a, const std::string& b) {
  const std::string x = read_text(a + "/series/accelerometer.csv");
  EXPECT_GT(x.size(), 1000u);
  EXPECT_TRUE(x == read_text(b + "/series/accelerometer.csv")) << "accelerometer series differ";
  EXPECT_EQ(scincus::test::summary_without_machine_figures(read_text(a + "/summary.json")),
            scincus::test::summary_without_machine_figures(read_text(b + "/summary.json")));
}

TEST(DemCheckpoint, ResumedImpactEqualsUninterruptedBitForBit) {
  ImpactDirs d = impact_setup("dem_ckpt");
  auto r = run_scincus("run " + d.scene_args + " --out " + d.root + "/whole");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Checkpoints every 1 ms; stopped after the sphere has hit the bed, resumed twice.
  r = run_scincus("run " + d.scene_args + " --out " + d.root + "/split --checkpoint-every 0.001 --stop-at 0.0043");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  r = run_scincus("run --resume " + d.root + "/split --quiet --stop-at 0.0081");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  r = run_scincus("run --resume " + d.root + "/split --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_impact(d.root + "/whole", d.root + "/split");
  // The resumed run did continue the impact, not restart it.
  EXPECT_GT(scincus::test::json_number(read_text(d.root + "/split/summary.json"), "peak_acceleration_g"), 0.5);
}

TEST(DemCheckpoint, ResumeAtAnotherThreadCountContinuesTheSameImpact) {
  // The bed (~1,500 beads) is below the default 4,000 particles per thread:
  // particles_per_thread = 500 makes the runs really use 2 threads.
  ImpactDirs d = impact_setup("dem_ckpt_threads");
  const std::string threads = " --set contacts.dem.particles_per_thread=500";
  auto r = run_scincus("run " + d.scene_args + threads + " --out " + d.root + "/whole --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_scincus("run " + d.scene_args + threads + " --out " + d.root + "/split --threads 1 --checkpoint-every 0.002"
                  " --stop-at 0.005");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  r = run_scincus("run --resume " + d.root + "/split --quiet --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string whole = read_text(d.root + "/whole/summary.json"), split = read_text(d.root + "/split/summary.json");
  EXPECT_NE(split.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NE(whole.find("\"dem_threads\": 2"), std::string::npos) << whole;
  EXPECT_NE(split.find("\"dem_threads\": 2"), std::string::npos) << split;
  // 1 thread then 2 against 2 throughout: the same impact to round-off
  // (the sums over threads differ in order), not bit for bit
  for (const char* key : {"peak_acceleration_g", "penetration_depth_m"}) {
    const double a = scincus::test::json_number(whole, key), b = scincus::test::json_number(split, key);
    EXPECT_NEAR(a, b, 1e-6 * std::fabs(a)) << key;
  }
}

}  // namespace
