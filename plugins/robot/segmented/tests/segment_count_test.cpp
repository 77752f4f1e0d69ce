// Robots of many short segments (docs/model.md §6.4: N up to 48 at a fixed body
// length). Once a segment is shorter than it is wide, the end discs of
// segments i and i+2 overlap; the segments of one robot must not collide with
// each other in Bullet (they once did, and the chain blew up: tracking errors
// of 37-44 degrees in empty space for N >= 20).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_util.h"

namespace {

using scincus::test::json_number;
using scincus::test::read_text;

struct Tracking {
  double max_error_deg = NAN;
  double largest_angle_rad = 0;  // the joints really move
};

// 0.3 s at 1 Hz with the amplitude ramped in over the first 0.1 s: two
// tenths of a second at the full amplitude (beta0 ~ 0.9 rad).
Tracking track(int segments, const std::string& end_shape = "round") {
  const std::string dir = scincus::test::make_temp_dir("segments");
  scincus::test::write_text(dir + "/s.yaml",
                            "world: {dt_s: 2.0e-5, duration_s: 0.3, gravity_m_s2: [0, 0, -9.81]}\n"
                            "robot: {type: segmented, segments: " + std::to_string(segments) +
                                ", motion: fixed_depth, end_shape: " + end_shape + "}\n"
                            "gait: {type: traveling_wave, frequency_hz: 1.0, ramp_cycles: 0.1}\n"
                            "sensors: {joint_torque: {rate_hz: 1000}}\n");
  auto r = scincus::test::run_scincus("run " + dir + "/s.yaml --quiet --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  Tracking t;
  t.max_error_deg = json_number(read_text(dir + "/out/summary.json"), "joint_tracking_max_deg");
  const auto cols = scincus::test::read_csv_columns(dir + "/out/series/joint_torque.csv");
  for (std::size_t j = 1; j < cols.size(); j += 3)
    for (double a : cols[j]) t.largest_angle_rad = std::max(t.largest_angle_rad, std::fabs(a));
  return t;
}

TEST(SegmentCount, ChainsOfShortSegmentsTrackTheGait) {
  for (int n : {24, 48}) {
    const Tracking t = track(n);
    EXPECT_LT(t.max_error_deg, 0.01) << n << " segments";
    // the wave's largest joint angle beta0 * xi at full amplitude; 0.9 rad for N = 7, less for more joints
    EXPECT_GT(t.largest_angle_rad, 0.1) << n << " segments";
  }
}

// Flat ends (boxes joint to joint, the sensitivity table's other end shape)
// change the bodies' shape and inertia, not the chain: it tracks as well.
TEST(SegmentCount, FlatEndedChainTracksTheGait) {
  const Tracking t = track(7, "flat");
  EXPECT_LT(t.max_error_deg, 0.01);
  EXPECT_GT(t.largest_angle_rad, 0.5);
}

}  // namespace
