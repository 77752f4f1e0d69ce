// The history tangential model (`tangential: history`, Cundall-Strack) of
// hertz_coulomb against analytic results: a bead on a tilted floor rolls
// without slip below the sliding angle and slides with g (sin t - mu cos t)
// above it; the sliding force is mu F_n at slip speeds 10x apart (both
// models); a poured bed comes to rest; xi survives neighbour rebuilds and
// checkpoints; 1 and 2 threads agree to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact/dem/tests/dem_test_util.h"

using namespace demtest;
using scincus::dem::Engine;
using scincus::dem::HertzCoulomb;

namespace {

const double kR = 0.00587 / 2;  // the study's mean bead radius (m)
const double kG = 9.81;

HertzCoulomb::Params history_params(double mu) {
  HertzCoulomb::Params p;
  p.mu_pp = mu;
  p.history = true;
  return p;
}

// A floor-only container (the bead never reaches the side walls) with
// gravity tilted by theta about y: the floor is an incline down +x.
EngineConfig incline_config(double theta_rad, double dt) {
  EngineConfig c;
  c.container.lo[0] = c.container.lo[1] = -1;
  c.container.lo[2] = 0;
  c.container.hi[0] = c.container.hi[1] = c.container.hi[2] = 1;
  c.container.side_x = c.container.side_y = c.container.lid = false;
  c.gravity[0] = kG * std::sin(theta_rad);
  c.gravity[1] = 0;
  c.gravity[2] = -kG * std::cos(theta_rad);
  c.dt = dt;
  return c;
}

struct InclineRun {
  double accel_m_s2;     // from the centre's velocity over the measured interval
  double slip_m;         // distance the contact point slid over that interval
};

// A bead resting on the incline at its equilibrium overlap, released at rest;
// acceleration and contact-point slip measured from 0.05 s to 0.25 s.
InclineRun run_incline(const HertzCoulomb::Params& p, double theta_rad) {
  Engine<HertzCoulomb> e(incline_config(theta_rad, 1e-5), p);
  const double m = mass(kR), fn = m * kG * std::cos(theta_rad);
  const double delta = std::pow(fn / p.k, 2.0 / 3.0);
  ParticleArrays a;
  a.push(0, 0, kR - delta, kR);
  e.set_particles(a);
  e.run(5000);
  const auto q0 = e.particles();
  double slip = 0;
  const int steps = 20000;
  for (int s = 0; s < steps; ++s) {
    e.run(1);
    const auto q = e.particles();
    const double lever = kR - 0.5 * delta;
    slip += 1e-5 * (q.vx[0] - q.wy[0] * lever);  // contact point speed along the incline
  }
  const auto q1 = e.particles();
  return {(q1.vx[0] - q0.vx[0]) / (steps * 1e-5), slip};
}

}  // namespace

TEST(DemHistory, BeadOnInclineRollsWithoutSlipBelowTheSlidingAngle) {
  // A solid sphere rolls without slipping while tan(theta) < 7/2 mu, at
  // a = 5/7 g sin(theta): static friction holds its contact point still.
  // (A free sphere never stays put on an incline; it would only if it could
  // not roll.) The viscous law instead creeps at its regularisation speed.
  const double mu = 0.3, theta = std::atan(0.5);  // tan 0.5 < 1.05
  const InclineRun h = run_incline(history_params(mu), theta);
  const double a_roll = 5.0 / 7.0 * kG * std::sin(theta);
  EXPECT_NEAR(h.accel_m_s2, a_roll, 0.02 * a_roll);
  // elastic bound on the slip: the spring's stretch at mu F_n is below
  // mu F_n / k_t = 1e-6 m for this bead; the contact point does not creep
  EXPECT_LT(std::fabs(h.slip_m), 2e-6);
  HertzCoulomb::Params viscous;
  viscous.mu_pp = mu;
  const InclineRun v = run_incline(viscous, theta);
  EXPECT_NEAR(v.accel_m_s2, a_roll, 0.02 * a_roll);
  EXPECT_GT(std::fabs(v.slip_m), 10 * std::fabs(h.slip_m)) << "the viscous law slips at its regularisation speed";
}

TEST(DemHistory, BeadOnInclineSlidesWithCoulombAccelerationAboveTheSlidingAngle) {
  const double mu = 0.3;
  for (double tan_theta : {1.5, 2.5}) {  // above 7/2 mu = 1.05: it slides
    const double theta = std::atan(tan_theta);
    const InclineRun h = run_incline(history_params(mu), theta);
    const double a = kG * (std::sin(theta) - mu * std::cos(theta));
    EXPECT_NEAR(h.accel_m_s2, a, 0.02 * a) << "tan(theta) = " << tan_theta;
    EXPECT_GT(h.slip_m, 0.01);
  }
}

TEST(DemHistory, SlidingForceIsMuFnAtSlipSpeedsTenTimesApartForBothModels) {
  // A bead launched along the floor without spin slides: friction = mu m g
  // against the slip, whatever the slip speed once above the viscous law's
  // regularisation speed (mu F_n / gamma_t = 4 mm/s here).
  const double mu = 0.3;
  for (bool history : {false, true}) {
    HertzCoulomb::Params p;
    p.mu_pp = mu;
    p.history = history;
    for (double v0 : {0.05, 0.5}) {
      Engine<HertzCoulomb> e(incline_config(0.0, 1e-5), p);
      const double m = mass(kR), delta = std::pow(m * kG / p.k, 2.0 / 3.0);
      ParticleArrays a;
      a.push(0, 0, kR - delta, kR, v0, 0, 0);
      e.set_particles(a);
      e.run(50);  // the spring loads up within a few steps
      const double va = e.particles().vx[0];
      const int steps = 200;  // 2 ms: still sliding (rolling sets in after 2 v0 / (7 mu g) >= 4.8 ms)
      e.run(steps);
      const double decel = (va - e.particles().vx[0]) / (steps * 1e-5);
      EXPECT_NEAR(decel * m, mu * m * kG, 0.01 * mu * m * kG) << (history ? "history" : "viscous") << " v0 " << v0;
    }
  }
}

namespace {

BedSpec small_bed() {
  BedSpec s;
  s.container.hi[0] = 0.05;
  s.container.hi[1] = 0.04;
  s.container.hi[2] = 1;
  s.fill_depth = 0.03;
  return s;
}

double mean_speed(const ParticleArrays& q) {
  double sum = 0;
  for (std::size_t i = 0; i < q.size(); ++i) sum += std::sqrt(q.vx[i] * q.vx[i] + q.vy[i] * q.vy[i] + q.vz[i] * q.vz[i]);
  return sum / q.size();
}

}  // namespace

TEST(DemHistory, PouredBedComesToRestWhereTheViscousOneCreeps) {
  double speed[2];
  for (int h = 0; h < 2; ++h) {
    HertzCoulomb::Params p;
    p.history = h == 1;
    EngineConfig c;
    c.container = small_bed().container;
    c.threads = 1;
    Engine<HertzCoulomb> e(c, p);
    e.set_particles(pour(small_bed()));
    e.run(h == 1 ? 100000 : 60000);  // poured, fallen and settled: 1 s (history), 0.6 s (viscous)
    speed[h] = mean_speed(e.particles());
  }
  EXPECT_LT(speed[1], 1e-5) << "history: the bed comes to rest";
  EXPECT_GT(speed[0], 10 * speed[1]) << "viscous: the bed creeps (" << speed[0] << " m/s)";
}

namespace {

// A small poured bed settled for 0.25 s (once, on one thread, then loaded
// from its saved state at any thread count: pouring is chaotic and would
// amplify round-off), then a sphere body pushed down into it at 0.1 m/s
// while it swings along x; history on.
const SettledBed& settled_bed() {
  static const SettledBed bed = settle_bed<HertzCoulomb>(small_bed(), history_params(0.08), 25000);
  return bed;
}

struct BedWithBody {
  Engine<HertzCoulomb> engine;
  double top_m = 0, t0_s = 0;
  explicit BedWithBody(int threads) : engine(config(threads), history_params(0.08)) {
    const SettledBed& b = settled_bed();
    scincus::StateReader in(b.state.data(), b.state.size(), "settled bed");
    engine.load_state(in);
    top_m = b.top_m;
    t0_s = b.t0_s;
  }
  static EngineConfig config(int threads) {
    EngineConfig c;
    c.container = small_bed().container;
    c.threads = threads;
    return c;
  }
  void set_body(double t_s) {
    scincus::dem::BodyState b;
    b.shape = 0;
    const double t = t_s - t0_s;
    b.radius = 0.008;
    b.pos[0] = 0.025 + 0.005 * std::sin(20 * t);
    b.pos[1] = 0.02;
    b.pos[2] = top_m + b.radius + 0.001 - 0.1 * t;
    b.v[0] = 0.1 * std::cos(20 * t);
    b.v[2] = -0.1;
    engine.set_bodies({b});
  }
  void run(int steps, int per_call = 20) {
    for (int s = 0; s < steps; s += per_call) {
      set_body(engine.time_s());
      engine.run(per_call);
    }
  }
};

}  // namespace

TEST(DemHistory, SameThreadsBitIdenticalAndOneAgainstTwoThreadsToRoundOff) {
  BedWithBody a(2), b(2), c(1);
  for (auto* x : {&a, &b, &c}) x->run(8000);
  const ParticleArrays pa = a.engine.particles(), pb = b.engine.particles(), pc = c.engine.particles();
  ASSERT_GT(pa.size(), 200u);
  double dmax = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.x[i], pb.x[i]);
    ASSERT_EQ(pa.wz[i], pb.wz[i]);
    dmax = std::max({dmax, std::fabs(pa.x[i] - pc.x[i]), std::fabs(pa.y[i] - pc.y[i]), std::fabs(pa.z[i] - pc.z[i])});
  }
  EXPECT_GT(a.engine.rebuilds(), 3);
  EXPECT_LT(dmax, 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.engine.body_loads()[0].force[k], c.engine.body_loads()[0].force[k], 1e-6);
}

TEST(DemHistory, ContactHistorySurvivesNeighbourRebuilds) {
  // The same run with the list rebuilt (and the particles re-sorted) every
  // 20 steps: only the order of force sums changes, so positions agree to
  // round-off. Losing xi at a rebuild would release every contact's spring.
  BedWithBody a(1), b(1);
  a.run(6000);
  b.run(6000);
  for (int s = 0; s < 100; ++s) {
    a.run(20);
    b.engine.set_threads(1);  // forces a rebuild
    b.run(20);
  }
  const ParticleArrays pa = a.engine.particles(), pb = b.engine.particles();
  EXPECT_GT(b.engine.rebuilds(), a.engine.rebuilds() + 50);
  double dmax = 0, vmax = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    dmax = std::max({dmax, std::fabs(pa.x[i] - pb.x[i]), std::fabs(pa.z[i] - pb.z[i])});
    vmax = std::max(vmax, std::fabs(pa.vx[i] - pb.vx[i]));
  }
  EXPECT_LT(dmax, 1e-10);
  EXPECT_LT(vmax, 1e-7);
}

TEST(DemHistory, SavedAndLoadedEngineContinuesBitIdentically) {
  for (int pending = 0; pending < 2; ++pending) {
    BedWithBody a(2), b(2);
    a.run(4000);
    if (pending) a.engine.set_threads(2);  // saved while a rebuild is due: xi carried in the checkpoint
    scincus::StateWriter out;
    a.engine.save_state(out);
    scincus::StateReader in(out.buffer().data(), out.buffer().size(), "test");
    b.set_body(a.engine.time_s());
    b.engine.load_state(in);
    EXPECT_TRUE(in.at_end());
    a.run(3000);
    b.run(3000);
    const ParticleArrays x = a.engine.particles(), y = b.engine.particles();
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_EQ(x.x[i], y.x[i]) << i << " pending " << pending;
      ASSERT_EQ(x.wy[i], y.wy[i]) << i << " pending " << pending;
    }
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.engine.body_loads()[0].force[k], b.engine.body_loads()[0].force[k]);
  }
}
