// The split of a body's load into its end caps' share (BodyLoad.end_force):
// exactly the contacts beyond a segment prism's straight part; and of that
// into the front cap's (BodyLoad.front_end_force, the +x end).
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_util.h"

using namespace scincus::dem;

TEST(DemBodies, EndCapForceIsTheForceOfTheContactsBeyondTheStraightPart) {
  // A segment prism along x (straight part 0.05 m, width 0.028 m): beads
  // pressed on its front cap only, then on its flank only, then on both.
  scincus::dem::HertzCoulomb::Params p;
  EngineConfig c = demtest::open_config(1e-6);
  const double r = 0.003, press = 2e-5;
  BodyState b;
  b.shape = 2;
  b.length = 0.05; b.width = 0.028; b.height = 0.054;
  ParticleArrays cap, flank, back;
  for (int k = -2; k <= 2; ++k) {
    const double a = 0.3 * k;  // angle on the front half-disc
    const double rr = 0.014 + r - press;
    cap.push(0.025 + rr * std::cos(a), rr * std::sin(a), 0.01 * k, r, -0.1, 0, 0);
    back.push(-0.025 - rr * std::cos(a), rr * std::sin(a), 0.01 * k, r, 0.1, 0, 0);
    flank.push(0.005 * k, 0.014 + r - press, 0.01 * k, r, 0, -0.1, 0);
  }
  auto loads = [&](const ParticleArrays& a) {
    scincus::dem::Engine<scincus::dem::HertzCoulomb> e(c, p);
    e.set_particles(a);
    e.set_bodies({b});
    e.run(1);
    return e.body_loads()[0];
  };
  const BodyLoad on_cap = loads(cap), on_flank = loads(flank), on_back = loads(back);
  ParticleArrays both = cap;
  for (std::size_t i = 0; i < flank.size(); ++i) both.push(flank.x[i], flank.y[i], flank.z[i], r, 0, -0.1, 0);
  const BodyLoad on_both = loads(both);
  ASSERT_EQ(on_cap.contacts, 5);
  ASSERT_EQ(on_flank.contacts, 5);
  ASSERT_EQ(on_back.contacts, 5);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(on_cap.end_force[k], on_cap.force[k]);
    EXPECT_EQ(on_flank.end_force[k], 0.0);
    EXPECT_NEAR(on_both.end_force[k], on_cap.force[k], 1e-12);
    EXPECT_EQ(on_cap.front_end_force[k], on_cap.force[k]);
    EXPECT_EQ(on_back.end_force[k], on_back.force[k]);
    EXPECT_EQ(on_back.front_end_force[k], 0.0);
    EXPECT_EQ(on_flank.front_end_force[k], 0.0);
  }
  EXPECT_GT(on_back.force[0], 0.1);  // and beads behind the back cap push it forward (+x)
  EXPECT_LT(on_cap.force[0], -0.1);  // beads ahead of the front cap push the body back (-x)
}
