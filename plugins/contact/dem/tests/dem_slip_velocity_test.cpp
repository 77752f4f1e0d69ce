// EngineConfig::slip_at_full_radius (the dem plugin's `slip_velocity`): the
// rolling part of the slip from the contact point's lever r - delta/2 (the
// default) or from the full radius r (LAMMPS's convention), against the
// law written out by hand: a particle spinning in place on the floor, and
// two equal particles counter-rotating against each other, both slowly
// enough that the friction stays viscous (F_t = gamma_t_coef sqrt(delta)
// |v_slip| below mu F_n), so the force measures the slip speed itself.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem_test_util.h"

using namespace demtest;
using scincus::dem::Engine;
using scincus::dem::HertzCoulomb;
using scincus::dem::ParticleContacts;

namespace {

const double r = 0.00581 / 2, delta = 4e-5, spin = 0.02;  // m, m, rad/s

// The friction the law gives for a slip of speed v at overlap delta.
double viscous_friction(const HertzCoulomb::Params& p, double v) { return p.gamma_t_coef * std::sqrt(delta) * v; }

// The contact force on each particle twice: evaluated on the state
// (particle_contacts) and applied by one step from it (m dv / dt, the step's
// own pair kernel and wall code).
struct Forces {
  ParticleContacts evaluated;
  std::vector<double> stepped_x, stepped_y;
};

Forces forces_of(const EngineConfig& config, const ParticleArrays& particles) {
  Engine<HertzCoulomb> e(config, HertzCoulomb::Params{});
  e.set_particles(particles);
  Forces f;
  f.evaluated = e.particle_contacts();
  e.run(1);
  const ParticleArrays q = e.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    f.stepped_x.push_back(mass(q.radius[i]) * (q.vx[i] - particles.vx[i]) / config.dt);
    f.stepped_y.push_back(mass(q.radius[i]) * (q.vy[i] - particles.vy[i]) / config.dt);
  }
  return f;
}

TEST(SlipVelocity, FloorContactSlipsAtTheLeverOrAtTheRadius) {
  const HertzCoulomb::Params p;
  EngineConfig c = open_config(1e-6);
  c.container.floor = true;
  c.container.lo[2] = 0;
  ParticleArrays a;
  a.push(0, 0, r - delta, r, 0, 0, 0, 0, spin, 0);  // spinning about y: the contact point slides along -x
  for (const bool full : {false, true}) {
    c.slip_at_full_radius = full;
    const Forces f = forces_of(c, a);
    const double lever = full ? r : r - 0.5 * delta;
    const double expected = viscous_friction(p, spin * lever);
    ASSERT_LT(expected, p.mu_pp * p.k * delta * std::sqrt(delta));  // viscous, not Coulomb
    EXPECT_NEAR(f.evaluated.fx[0], expected, 1e-12 * expected) << (full ? "full_radius" : "contact_point");
    EXPECT_NEAR(f.stepped_x[0], expected, 1e-6 * expected) << (full ? "full_radius" : "contact_point");
  }
}

TEST(SlipVelocity, PairSlipsAtTheLeversOrAtTheRadii) {
  const HertzCoulomb::Params p;
  EngineConfig c = open_config(1e-6);
  ParticleArrays a;
  const double gap = 2 * r - delta;
  // counter-rotating about z, side by side along x: their contact points
  // move in opposite directions along y, the slip is 2 spin lever
  a.push(0, 0, 0, r, 0, 0, 0, 0, 0, spin);
  a.push(gap, 0, 0, r, 0, 0, 0, 0, 0, spin);
  for (const bool full : {false, true}) {
    c.slip_at_full_radius = full;
    const Forces f = forces_of(c, a);
    const double lever = full ? r : r - 0.5 * delta;
    const double expected = viscous_friction(p, 2 * spin * lever);
    ASSERT_LT(expected, p.mu_pp * p.k * delta * std::sqrt(delta));
    EXPECT_NEAR(std::fabs(f.evaluated.fy[0]), expected, 1e-12 * expected) << (full ? "full_radius" : "contact_point");
    EXPECT_NEAR(f.evaluated.fy[0], -f.evaluated.fy[1], 1e-15);
    EXPECT_NEAR(std::fabs(f.stepped_y[0]), expected, 1e-6 * expected) << (full ? "full_radius" : "contact_point");
  }
}

}  // namespace
