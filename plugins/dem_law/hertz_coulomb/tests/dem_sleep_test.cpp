// Sleeping particles (dem::SleepConfig, the dem plugin's sleep_speed_m_s):
// the still part of a bed falls asleep and is held at rest, a body wakes what
// it comes near, the force on a body moving through the bed stays within a
// stated bound of the plain path, and runs with sleep are deterministic and
// resume bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "contact/dem/tests/dem_test_util.h"

using namespace demtest;
using scincus::dem::Engine;
using scincus::dem::HertzCoulomb;
using scincus::dem::SleepConfig;

namespace {

constexpr double kPd = 0.00587;  // the study's mean diameter (m)
constexpr double kSleepDistancePd = 6;  // the dem plugin's default sleep_distance_pd

// A long, shallow bed (0.16 x 0.04 m, 0.05 m deep: about 1,900 beads) poured
// and settled once with the study's viscous law, then loaded at any thread count.
BedSpec long_bed() {
  BedSpec s;
  s.container.hi[0] = 0.16;
  s.container.hi[1] = 0.04;
  s.container.hi[2] = 1;
  s.fill_depth = 0.05;
  return s;
}

const SettledBed& settled_bed() {
  static const SettledBed bed = settle_bed<HertzCoulomb>(long_bed(), HertzCoulomb::Params{}, 30000);
  return bed;
}

SleepConfig sleep_at(double speed_m_s) {
  SleepConfig s;
  s.speed_m_s = speed_m_s;
  s.body_distance_m = kSleepDistancePd * kPd;
  return s;
}

// A sphere (r = 8 mm) that enters the bed at x = 0.03 m from above at 0.5 m/s
// to 12 mm below the surface (in 42 ms) while ploughing along +x at 0.1 m/s:
// it disturbs the bed near it while the far end stays still.
struct Plough {
  Engine<HertzCoulomb> engine;
  double top_m = 0, t0_s = 0;
  Plough(int threads, double sleep_speed_m_s) : engine(config(threads), HertzCoulomb::Params{}) {
    const SettledBed& b = settled_bed();
    scincus::StateReader in(b.state.data(), b.state.size(), "settled bed");
    engine.load_state(in);
    top_m = b.top_m;
    t0_s = b.t0_s;
    engine.set_sleep(sleep_at(sleep_speed_m_s));
  }
  static EngineConfig config(int threads) {
    EngineConfig c;
    c.container = long_bed().container;
    c.threads = threads;
    return c;
  }
  scincus::dem::BodyState body(double t_s) const {
    scincus::dem::BodyState b;
    b.shape = 0;
    b.radius = 0.008;
    const double t = t_s - t0_s, z_start = top_m + b.radius + 0.001, z_end = top_m - 0.012;
    b.pos[0] = 0.03 + 0.1 * t;
    b.pos[1] = 0.02;
    b.pos[2] = std::max(z_end, z_start - 0.5 * t);  // enters from above at 0.5 m/s
    b.v[0] = 0.1;
    b.v[2] = b.pos[2] > z_end ? -0.5 : 0.0;
    return b;
  }
  // Returns the body's mean force along x over the steps (N).
  double run(int steps, int per_call = 20) {
    double sum = 0;
    for (int s = 0; s < steps; s += per_call) {
      engine.set_bodies({body(engine.time_s())});
      engine.run(per_call);
      sum += engine.body_loads()[0].force[0];
    }
    return sum / (steps / per_call);
  }
};

}  // namespace

TEST(DemSleep, TheStillEndSleepsAtRestAndTheBodyKeepsItsNeighboursAwake) {
  Plough p(1, 5e-3);
  p.run(4000);  // 0.04 s: the far end has been slow for several checks
  const ParticleArrays before = p.engine.particles();
  ASSERT_GT(before.size(), 1500u);
  const double asleep_share = static_cast<double>(p.engine.stats().asleep) / before.size();
  EXPECT_GT(asleep_share, 0.2) << "the still end sleeps";
  EXPECT_LT(asleep_share, 0.9) << "the ploughed part does not";
  // Step by step (a particle changes state at most once a step): sleepers
  // carry exactly zero velocity (nothing else does in a bed under gravity),
  // and one at rest before and after a step did not move in it; none lies
  // within the sleep distance of the body (its bounding sphere).
  int held = 0;
  ParticleArrays after = before;
  for (int step = 0; step < 20; ++step) {
    const ParticleArrays prev = after;
    p.run(1, 1);
    after = p.engine.particles();
    const scincus::dem::BodyState b = p.body(p.engine.time_s());
    for (std::size_t i = 0; i < after.size(); ++i) {
      const bool rest_before = prev.vx[i] == 0 && prev.vy[i] == 0 && prev.vz[i] == 0;
      const bool rest_after = after.vx[i] == 0 && after.vy[i] == 0 && after.vz[i] == 0;
      if (!rest_after) continue;
      const double dx = after.x[i] - b.pos[0], dy = after.y[i] - b.pos[1], dz = after.z[i] - b.pos[2];
      ASSERT_GT(std::sqrt(dx * dx + dy * dy + dz * dz), b.radius + kSleepDistancePd * kPd - 0.001)
          << "particle " << i << " asleep next to the body";
      if (!rest_before) continue;
      if (step == 19) ++held;
      ASSERT_EQ(after.x[i], prev.x[i]) << i;
      ASSERT_EQ(after.z[i], prev.z[i]) << i;
    }
  }
  EXPECT_GT(held, 0.15 * after.size());
}

TEST(DemSleep, ASleeperABodyWakesFeelsOnlyThisStepsForces) {
  // A sleeper's force entries collect what its awake neighbours' pairs add
  // while it sleeps (never read; the next rebuild zeroes them). A body that
  // touches a sleeper wakes it at once, and its step must see that step's
  // forces alone: the same as in the same state resumed from a checkpoint,
  // whose buffers start at zero.
  Plough a(1, 5e-3);
  a.run(4010, 10);  // between two sleep checks (every 200 steps): the sleepers have collected
  scincus::StateWriter out;
  a.engine.save_state(out);
  Plough c(1, 5e-3);
  scincus::StateReader in(out.buffer().data(), out.buffer().size(), "test");
  c.engine.load_state(in);
  // a sleeper touching an awake bead, and a small sphere just touching it
  // from the other side
  const ParticleArrays q = a.engine.particles();
  auto at_rest = [&](std::size_t i) { return q.vx[i] == 0 && q.vy[i] == 0 && q.vz[i] == 0; };
  int k = -1, j = -1;
  for (std::size_t i = 0; i < q.size() && k < 0; ++i) {
    if (!at_rest(i)) continue;
    for (std::size_t m = 0; m < q.size(); ++m) {
      const double dx = q.x[i] - q.x[m], dy = q.y[i] - q.y[m], dz = q.z[i] - q.z[m];
      if (m != i && !at_rest(m) && std::sqrt(dx * dx + dy * dy + dz * dz) < q.radius[i] + q.radius[m]) {
        k = static_cast<int>(i);
        j = static_cast<int>(m);
        break;
      }
    }
  }
  ASSERT_GE(k, 0) << "a sleeper next to an awake bead";
  const double d[3] = {q.x[k] - q.x[j], q.y[k] - q.y[j], q.z[k] - q.z[j]};
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  scincus::dem::BodyState b;
  b.shape = 0;
  b.radius = 0.0005;
  const double reach = q.radius[k] + b.radius - 5e-5;  // 0.05 mm of overlap
  b.pos[0] = q.x[k] + reach * d[0] / len;
  b.pos[1] = q.y[k] + reach * d[1] / len;
  b.pos[2] = q.z[k] + reach * d[2] / len;
  a.engine.set_bodies({b});
  c.engine.set_bodies({b});
  a.engine.run(1);
  c.engine.run(1);
  const ParticleArrays x = a.engine.particles(), y = c.engine.particles();
  EXPECT_FALSE(x.vx[k] == 0 && x.vy[k] == 0 && x.vz[k] == 0) << "the body woke it";
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(x.vx[i], y.vx[i]) << "particle " << i << (static_cast<int>(i) == k ? " (the one woken)" : "");
    ASSERT_EQ(x.vy[i], y.vy[i]) << i;
    ASSERT_EQ(x.vz[i], y.vz[i]) << i;
    ASSERT_EQ(x.wx[i], y.wx[i]) << i;
  }
}

TEST(DemSleep, BodyForceStaysWithinTheStatedBoundOfThePlainPath) {
  // Sleepers are held where they fell asleep: what they would still have
  // crept (below 5 mm/s, against the body's 0.1 m/s), and what the ploughed
  // grains would have pushed through them before a neighbour woke them, is
  // missing. Measured here: the mean drag over 80 ms of ploughing moves by
  // +5.8% (the plain path on 2 threads instead of 1: 0.00%); with sleepers
  // allowed next to the body (sleep distance 0 or 1 PD instead of 6) it moves
  // by +12% and -21%. Bound: 10%.
  Plough plain(1, 0), asleep(1, 5e-3);
  plain.run(4000);
  asleep.run(4000);
  const double f_plain = plain.run(8000), f_asleep = asleep.run(8000);
  ASSERT_LT(f_plain, -0.01) << "the bed holds the body back";
  EXPECT_NEAR(f_asleep, f_plain, 0.1 * std::fabs(f_plain));
  EXPECT_GT(asleep.engine.stats().asleep_fraction_mean, 0.2) << "the comparison has sleepers in it";
  std::printf("mean drag plain %.5f N, with sleep %.5f N (%+.2f%%), asleep on average %.0f%%\n", f_plain, f_asleep,
              100 * (f_asleep / f_plain - 1), 100 * asleep.engine.stats().asleep_fraction_mean);
}

TEST(DemSleep, SameThreadsBitIdenticalAndResumeBitIdentical) {
  Plough a(2, 5e-3), b(2, 5e-3);
  a.run(3000);
  b.run(3000);
  scincus::StateWriter out;
  a.engine.save_state(out);
  Plough c(2, 5e-3);
  scincus::StateReader in(out.buffer().data(), out.buffer().size(), "test");
  c.engine.load_state(in);
  EXPECT_TRUE(in.at_end());
  a.run(2000);
  b.run(2000);
  c.run(2000);
  const ParticleArrays x = a.engine.particles(), y = b.engine.particles(), z = c.engine.particles();
  ASSERT_EQ(x.size(), z.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(x.x[i], y.x[i]) << i;
    ASSERT_EQ(x.x[i], z.x[i]) << i;
    ASSERT_EQ(x.vz[i], z.vz[i]) << i;
  }
  EXPECT_EQ(a.engine.stats().asleep, c.engine.stats().asleep);
  EXPECT_GT(a.engine.stats().asleep, 0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.engine.body_loads()[0].force[k], c.engine.body_loads()[0].force[k]);
}

TEST(DemSleep, TwoThreadsShareTheAwakeWorkAndAgreeWithOne) {
  // The ploughed end is awake, the far end asleep: split by particle count,
  // the thread holding the ploughed end would hold most of the pairs.
  Plough one(1, 5e-3), two(2, 5e-3);
  const double f1 = one.run(4000), f2 = two.run(4000);
  const double asleep = static_cast<double>(two.engine.stats().asleep) / two.engine.particles().size();
  ASSERT_GT(asleep, 0.2) << "a bed partly asleep";
  const double share = two.engine.stats().busiest_thread_pair_share;
  std::printf("asleep %.0f%%, busiest thread's share of the pairs %.3f\n", 100 * asleep, share);
  // Split by particle count the busiest thread held 0.61 of the pairs here.
  EXPECT_LT(share, 0.56) << "each thread takes about half of the pair forces";
  // The split changes only which thread adds which pair: round-off.
  EXPECT_NEAR(f2, f1, 1e-6 * std::fabs(f1));
  EXPECT_EQ(one.engine.stats().asleep, two.engine.stats().asleep);
}

TEST(DemSleep, ThreadCountChangedMidRunKeepsAgreeingWithOne) {
  // The sleep check at the next rebuild reads the lists built at the old
  // thread count (one list here, two threads asking).
  Plough one(1, 5e-3), switched(1, 5e-3);
  const double f1a = one.run(2000), f2a = switched.run(2000);
  switched.engine.set_threads(2);
  const double f1b = one.run(2000), f2b = switched.run(2000);
  EXPECT_EQ(f2a, f1a);
  EXPECT_NEAR(f2b, f1b, 1e-6 * std::fabs(f1b));
  EXPECT_EQ(one.engine.stats().asleep, switched.engine.stats().asleep);
  EXPECT_GT(switched.engine.stats().asleep, 0);
}

TEST(DemSleep, TangentialHistoryRefusesSleep) {
  EngineConfig c;
  c.container = long_bed().container;
  HertzCoulomb::Params p;
  p.history = true;
  Engine<HertzCoulomb> e(c, p);
  EXPECT_THROW(e.set_sleep(sleep_at(5e-3)), scincus::InputError);
  EXPECT_NO_THROW(e.set_sleep(sleep_at(0)));
}
