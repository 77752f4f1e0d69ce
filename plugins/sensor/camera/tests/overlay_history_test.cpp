// The overlay's running figures, fed synthetic frames: an intruder's depth,
// vertical speed and acceleration against the motion that made the frames.
#include <gtest/gtest.h>

#include <cmath>

#include "sensor/camera/render.h"

namespace {

using scincus::snapshots::BodyInfo;
using scincus::snapshots::Frame;
using scincus::snapshots::Header;

Header sphere_above_bed(double radius_m, double surface_z_m) {
  Header h;
  h.scene = "impact";
  BodyInfo b;
  b.name = "sphere";
  b.shape = 0;
  b.robot = 1;
  b.radius = radius_m;
  b.mass = 0.385;
  h.bodies.push_back(b);
  h.surface_z = surface_z_m;
  return h;
}

// z(t) = z0 + v0 t + a t^2 / 2: the backward differences of the frames give
// v at the middle of the last interval and a exactly, to round-off.
TEST(OverlayHistory, IntruderDepthSpeedAndAccelerationFollowTheFrames) {
  const double r = 0.03175, surface = 0.14, z0 = surface + r + 0.001, v0 = -1.4, a = 2.5 * 9.81, dt = 5e-4;
  const Header h = sphere_above_bed(r, surface);
  ASSERT_TRUE(scincus::render::overlay_shows_intruder(h));
  scincus::render::OverlayHistory history;
  for (int k = 0; k <= 20; ++k) {
    const double t = k * dt;
    Frame f;
    f.t = t;
    f.body_pose = {0.1, 0.1, z0 + v0 * t + 0.5 * a * t * t, 1, 0, 0, 0};
    history.add(h, f);
    const double lowest = f.body_pose[2] - r;
    EXPECT_NEAR(history.depth_m(), surface - lowest, 1e-12) << k;
    if (k >= 1) EXPECT_NEAR(history.vertical_speed_m_s(), v0 + a * (t - 0.5 * dt), 1e-9) << k;
    if (k >= 2) EXPECT_NEAR(history.vertical_acceleration_g(), a / 9.81, 1e-6) << k;
  }
  EXPECT_EQ(history.depth_history_m().size(), 21u);
  EXPECT_EQ(history.acceleration_history_g().size(), 21u);
}

TEST(OverlayHistory, SwimmersAndBedlessScenesShowNoIntruder) {
  Header swimmer = sphere_above_bed(0.01, 0.1);
  swimmer.has_gait = 1;
  EXPECT_FALSE(scincus::render::overlay_shows_intruder(swimmer));
  Header no_bed = sphere_above_bed(0.01, NAN);
  EXPECT_FALSE(scincus::render::overlay_shows_intruder(no_bed));
}

}  // namespace
