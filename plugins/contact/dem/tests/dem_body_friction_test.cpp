// Friction between beads and a body is mu_bp (not mu_pp), for both friction
// models: a bead launched without spin across the flat top of a box body
// slides with deceleration mu_bp g until it rolls, and the body feels the
// same friction force the other way.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_util.h"

using namespace scincus::dem;

TEST(DemBodyFriction, BeadSlidingOnABodyDeceleratesAtMuBpG) {
  const double r = 0.00587 / 2, g = 9.81, v0 = 0.2;
  for (bool history : {false, true}) {
    HertzCoulomb::Params p;
    p.mu_pp = 0.08;
    p.mu_bp = 0.4;
    p.history = history;
    EngineConfig c = demtest::open_config(1e-5);
    c.gravity[2] = -g;
    Engine<HertzCoulomb> e(c, p);
    BodyState box;
    box.shape = 1;
    box.half[0] = 0.1; box.half[1] = 0.1; box.half[2] = 0.01;  // top face at z = 0.01
    const double m = demtest::mass(r), delta = std::pow(m * g / p.k, 2.0 / 3.0);
    ParticleArrays a;
    a.push(0, 0, 0.01 + r - delta, r, v0, 0, 0);
    e.set_particles(a);
    e.set_bodies({box});
    e.run(50);
    const double va = e.particles().vx[0];
    const int steps = 400;  // 4 ms: sliding lasts 2 v0 / (7 mu_bp g) = 14.6 ms
    double fx = 0;
    for (int s = 0; s < steps; ++s) {
      e.set_bodies({box});
      e.run(1);
      fx += e.body_loads()[0].force[0];
    }
    const double decel = (va - e.particles().vx[0]) / (steps * 1e-5);
    EXPECT_NEAR(decel, p.mu_bp * g, 0.01 * p.mu_bp * g) << (history ? "history" : "viscous");
    // the body is dragged along by the bead: +x, mu_bp m g
    EXPECT_NEAR(fx / steps, p.mu_bp * m * g, 0.01 * p.mu_bp * m * g) << (history ? "history" : "viscous");
  }
}
