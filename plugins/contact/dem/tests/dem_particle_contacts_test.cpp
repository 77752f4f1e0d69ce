// EngineBase::particle_contacts, the snapshots' per-particle contact force
// and contact count: against the step itself (a step from rest of contact
// forces F changes a particle's velocity by dt (F/m + g), so the forces
// evaluated on a state are those the next step applies) and against counts
// made here by brute force, for pairs, the container's walls and a body of
// each shape; with contact history, the springs the last step left.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem_test_util.h"

using namespace demtest;
using scincus::dem::BodyState;
using scincus::dem::Engine;
using scincus::dem::HertzCoulomb;
using scincus::dem::LinearSpring;
using scincus::dem::ParticleContacts;
using scincus::dem::Rng;

namespace {

const double r_small = 0.00581 / 2, r_large = 0.00593 / 2;

// A box of 0.06 x 0.06 m (floor and side walls at 0 and 0.06), no lid, with
// a body in its middle; particles scattered, many touching each other, the
// walls and the body (overlaps up to 5e-5 m), all moving and spinning.
struct Scene {
  EngineConfig config;
  BodyState body;
  ParticleArrays particles;
};

Scene scene(int shape, unsigned seed) {
  Scene s;
  s.config = open_config(1e-6);
  auto& c = s.config.container;
  c.lo[0] = c.lo[1] = c.lo[2] = 0;
  c.hi[0] = c.hi[1] = 0.06;
  c.hi[2] = 1;
  c.floor = c.side_x = c.side_y = true;
  s.config.gravity[2] = -9.81;
  BodyState& b = s.body;
  b.shape = shape;
  b.radius = 0.01;
  b.half[0] = 0.012;
  b.half[1] = 0.008;
  b.half[2] = 0.01;
  b.length = 0.02;
  b.width = 0.014;
  b.height = 0.02;
  const double ang = 0.5;
  b.q[0] = std::cos(ang / 2);
  b.q[3] = std::sin(ang / 2);
  b.pos[0] = 0.03;
  b.pos[1] = 0.03;
  b.pos[2] = 0.025;
  b.v[0] = 0.05;
  b.w[2] = 1.0;
  Rng rng(seed);
  ParticleArrays& a = s.particles;
  // a loose lattice pushed together a little, jittered: pairs overlap by up to ~5e-5 m
  const double step = 2 * r_large - 3e-5;
  for (double z = r_large - 4e-5; z < 0.045; z += step)
    for (double y = r_large - 4e-5; y < 0.06 - r_large + 4e-5; y += step)
      for (double x = r_large - 4e-5; x < 0.06 - r_large + 4e-5; x += step) {
        if (rng.uniform() < 0.5) continue;  // half the sites: some particles without contacts
        const double r = rng.uniform() < 0.5 ? r_small : r_large;
        const double px = x + 1e-5 * (2 * rng.uniform() - 1), py = y + 1e-5 * (2 * rng.uniform() - 1),
                     pz = z + 1e-5 * (2 * rng.uniform() - 1);
        double m[9], nl[3];
        scincus::dem::detail::quat_to_matrix(b.q, m);
        const double rel[3] = {px - b.pos[0], py - b.pos[1], pz - b.pos[2]};
        const double pl[3] = {m[0] * rel[0] + m[3] * rel[1] + m[6] * rel[2],
                              m[1] * rel[0] + m[4] * rel[1] + m[7] * rel[2],
                              m[2] * rel[0] + m[5] * rel[1] + m[8] * rel[2]};
        const double d = scincus::dem::detail::shape_distance(b, pl, nl);
        if (d < r - 5e-5) continue;  // not deep in the body
        a.push(px, py, pz, r, 0.05 * (2 * rng.uniform() - 1), 0.05 * (2 * rng.uniform() - 1),
               0.05 * (2 * rng.uniform() - 1), 3 * (2 * rng.uniform() - 1), 3 * (2 * rng.uniform() - 1),
               3 * (2 * rng.uniform() - 1));
      }
  // ids in no relation to the positions (the engine sorts memory by cell):
  // pairs meet with either id first
  for (std::size_t i = a.size() - 1; i > 0; --i) {
    const std::size_t j = static_cast<std::size_t>(rng.uniform() * (i + 1));
    for (auto* v : {&a.x, &a.y, &a.z, &a.radius, &a.vx, &a.vy, &a.vz, &a.wx, &a.wy, &a.wz}) std::swap((*v)[i], (*v)[j]);
  }
  return s;
}

// Contacts counted by brute force on particles in id order.
std::vector<int> brute_force_counts(const ParticleArrays& p, const EngineConfig& cfg, const BodyState& b) {
  std::vector<int> n(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]) < p.radius[i] + p.radius[j]) {
        ++n[i];
        ++n[j];
      }
    const auto& c = cfg.container;
    const double r = p.radius[i];
    n[i] += (p.z[i] < c.lo[2] + r) + (p.x[i] < c.lo[0] + r) + (p.x[i] > c.hi[0] - r) + (p.y[i] < c.lo[1] + r) +
            (p.y[i] > c.hi[1] - r);
    double m[9], nl[3];
    scincus::dem::detail::quat_to_matrix(b.q, m);
    const double rel[3] = {p.x[i] - b.pos[0], p.y[i] - b.pos[1], p.z[i] - b.pos[2]};
    const double pl[3] = {m[0] * rel[0] + m[3] * rel[1] + m[6] * rel[2], m[1] * rel[0] + m[4] * rel[1] + m[7] * rel[2],
                          m[2] * rel[0] + m[5] * rel[1] + m[8] * rel[2]};
    n[i] += scincus::dem::detail::shape_distance(b, pl, nl) < r;
  }
  return n;
}

// particle_contacts() in id order.
ParticleContacts by_id(const scincus::dem::EngineBase& e) {
  const ParticleContacts c = e.particle_contacts();
  const auto v = e.view();
  ParticleContacts out = c;
  for (int i = 0; i < v.count; ++i) {
    const int k = v.id[i];
    out.fx[k] = c.fx[i];
    out.fy[k] = c.fy[i];
    out.fz[k] = c.fz[i];
    out.count[k] = c.count[i];
  }
  return out;
}

// The contact force each particle felt in the next step (of dt), from its velocity change.
std::vector<double> step_forces(scincus::dem::EngineBase& e, const EngineConfig& cfg, double dt) {
  const ParticleArrays before = e.particles();
  e.set_dt(dt);
  e.run(1);
  const ParticleArrays after = e.particles();
  std::vector<double> F(3 * before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    const double m = mass(before.radius[i]);
    F[3 * i] = m * ((after.vx[i] - before.vx[i]) / dt - cfg.gravity[0]);
    F[3 * i + 1] = m * ((after.vy[i] - before.vy[i]) / dt - cfg.gravity[1]);
    F[3 * i + 2] = m * ((after.vz[i] - before.vz[i]) / dt - cfg.gravity[2]);
  }
  return F;
}

template <class Law>
void expect_contacts_match_the_step(const typename Law::Params& params, int shape, int warm_steps, double step_dt,
                                    double tolerance_N) {
  Scene s = scene(shape, 11 + shape);
  Engine<Law> e(s.config, params);
  e.set_particles(s.particles);
  e.set_bodies({s.body});
  // with warm-up steps the neighbour list has been rebuilt and particles reordered in memory
  if (warm_steps > 0) {
    e.run(warm_steps);
    e.set_bodies({s.body});  // the body where it started (run() leaves it advanced)
  }
  const ParticleContacts c = by_id(e);
  const std::vector<int> expected = brute_force_counts(e.particles(), s.config, s.body);
  int touching = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(c.count[i], expected[i]) << "particle " << i << " shape " << shape;
    touching += expected[i] > 0;
  }
  ASSERT_GT(touching, static_cast<int>(expected.size()) / 3) << "the scene should be largely in contact";
  const std::vector<double> F = step_forces(e, s.config, step_dt);
  double scale = 0;
  for (double f : F) scale = std::max(scale, std::fabs(f));
  ASSERT_GT(scale, 1e-3);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(c.fx[i], F[3 * i], tolerance_N) << "particle " << i << " contacts " << c.count[i];
    EXPECT_NEAR(c.fy[i], F[3 * i + 1], tolerance_N) << "particle " << i;
    EXPECT_NEAR(c.fz[i], F[3 * i + 2], tolerance_N) << "particle " << i;
    if (c.count[i] == 0) {
      EXPECT_EQ(c.fx[i], 0.0);
    }
  }
}

TEST(DemParticleContacts, ForcesAreTheNextStepsAndCountsEveryContact) {
  for (int shape = 0; shape < 3; ++shape) {
    HertzCoulomb::Params p;
    p.mu_pp = 0.3;  // sliding and sticking contacts both
    expect_contacts_match_the_step<HertzCoulomb>(p, shape, 0, 1e-6, 1e-9);
    expect_contacts_match_the_step<HertzCoulomb>(p, shape, 300, 1e-6, 1e-9);
  }
  expect_contacts_match_the_step<LinearSpring>(LinearSpring::Params{}, 2, 50, 1e-6, 1e-9);
}

TEST(DemParticleContacts, ContactHistoryUsesTheStoredSprings) {
  // After 300 steps the springs hold forces of ~1e-2 N. The step compared
  // is 1e-10 s short, so that it advances them by a negligible kt dt v_t
  // (~1e-8 N): the forces agree to that, and would not by far if the
  // springs were not found.
  HertzCoulomb::Params p;
  p.history = true;
  p.mu_pp = 0.5;
  p.mu_bp = 0.5;
  for (int shape = 0; shape < 3; ++shape) expect_contacts_match_the_step<HertzCoulomb>(p, shape, 30, 1e-10, 1e-7);
}

TEST(DemParticleContacts, EmptyBed) {
  Engine<HertzCoulomb> e(open_config(1e-6), HertzCoulomb::Params{});
  const ParticleContacts c = e.particle_contacts();
  EXPECT_TRUE(c.fx.empty());
  EXPECT_TRUE(c.count.empty());
}

}  // namespace
