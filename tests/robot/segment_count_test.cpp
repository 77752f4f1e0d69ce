// Robots of many short segments (model.md §6.4: N up to 48 at a fixed body
// length). Once a segment is shorter than it is wide, the end discs of
// segments i and i+2 overlap; the segments of one robot must not collide with
// each other in Bullet (they once did, and the chain blew up: tracking errors
// of 37-44 degrees in empty space for N >= 20).
#include <gtest/gtest.h>

#include <string>

#include "test_util.h"

namespace {

using scincus::test::json_number;
using scincus::test::read_text;

double tracking_max_deg(int segments) {
  const std::string dir = scincus::test::make_temp_dir("segments");
  scincus::test::write_text(dir + "/s.yaml",
                            "world: {dt_s: 2.0e-5, duration_s: 0.1, gravity_m_s2: [0, 0, -9.81]}\n"
                            "robot: {type: segmented, segments: " + std::to_string(segments) +
                                ", motion: fixed_depth}\n"
                            "gait: {type: traveling_wave, frequency_hz: 1.0}\n"
                            "sensors: {joint_torque: {}}\n");
  auto r = scincus::test::run_scincus("run " + dir + "/s.yaml --quiet --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return json_number(read_text(dir + "/out/summary.json"), "joint_tracking_max_deg");
}

TEST(SegmentCount, ChainsOfShortSegmentsTrackTheGait) {
  for (int n : {24, 48}) EXPECT_LT(tracking_max_deg(n), 0.01) << n << " segments";
}

}  // namespace
