// The DEM engine against independent results (docs/model.md §1): head-on
// restitution and contact duration against RK4 of the same force law, energy
// conservation without dissipation, the sliding-to-rolling time, body contact
// force/torque balance, thread-count independence, and faults.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "dem_test_util.h"

using namespace demtest;
using scincus::dem::Engine;
using scincus::dem::HertzCoulomb;
using scincus::dem::LinearSpring;

namespace {

const double r1 = 0.00581 / 2, r2 = 0.00593 / 2;

struct Measured {
  double restitution, duration_s;
};

// Runs an engine step by step while `overlap()` > 0 and measures contact
// start/end (linear interpolation of the overlap's sign change) and the
// normal relative speed after separation.
template <class E, class Ov, class Vrel>
Measured measure(E& e, double v0, Ov overlap, Vrel vrel) {
  double prev = overlap(), t_prev = e.time_s();
  double t_start = NAN, t_end = NAN;
  for (int s = 0; s < 10000000; ++s) {
    e.run(1);
    const double o = overlap(), t = e.time_s();
    if (std::isnan(t_start) && prev <= 0 && o > 0) t_start = t_prev + (t - t_prev) * (-prev) / (o - prev);
    if (!std::isnan(t_start) && prev > 0 && o <= 0) {
      t_end = t_prev + (t - t_prev) * prev / (prev - o);
      break;
    }
    prev = o;
    t_prev = t;
  }
  e.run(5);
  return {vrel() / v0, t_end - t_start};
}

Measured dem_pair(const HertzCoulomb::Params& p, double v, double dt) {
  Engine<HertzCoulomb> e(open_config(dt), p);
  ParticleArrays a;
  const double gap = 2e-5;
  a.push(0, 0, 0, r1, 0.5 * v, 0, 0);
  a.push(r1 + r2 + gap, 0, 0, r2, -0.5 * v, 0, 0);
  e.set_particles(a);
  auto ov = [&] {
    const auto q = e.particles();
    return r1 + r2 - std::fabs(q.x[1] - q.x[0]);
  };
  auto vr = [&] {
    const auto q = e.particles();
    return q.vx[1] - q.vx[0];
  };
  return measure(e, v, ov, vr);
}

Measured dem_wall(const HertzCoulomb::Params& p, double v, double dt) {
  EngineConfig c = open_config(dt);
  c.container.lo[0] = 0;
  c.container.side_x = true;
  Engine<HertzCoulomb> e(c, p);
  ParticleArrays a;
  a.push(r1 + 2e-5, 0, 0, r1, -v, 0, 0);
  e.set_particles(a);
  auto ov = [&] { return r1 - e.particles().x[0]; };
  auto vr = [&] { return e.particles().vx[0]; };
  return measure(e, v, ov, vr);
}

Rk4Result reference(const HertzCoulomb::Params& p, double m, double v) {
  auto F = [&](double x, double xd) { return p.k * std::pow(x, 1.5) + p.G_n * xd * std::sqrt(x); };
  const double tc = HertzCoulomb::contact_duration(p, m, 0, v);
  return rk4_head_on(F, m, v, tc / 200000);
}

}  // namespace

TEST(DemCollision, PairRestitutionAndDurationMatchRk4) {
  HertzCoulomb::Params p;  // the study's k, G_n
  const double m1 = mass(r1), m2 = mass(r2), meff = m1 * m2 / (m1 + m2);
  for (double v : {0.1, 0.5, 1.0, 2.0, 3.0}) {
    const Rk4Result ref = reference(p, meff, v);
    const Measured got = dem_pair(p, v, ref.duration_s / 2000);
    EXPECT_NEAR(got.restitution, ref.restitution, 0.005 * ref.restitution) << "v=" << v;
    EXPECT_NEAR(got.duration_s, ref.duration_s, 0.005 * ref.duration_s) << "v=" << v;
    // the engine's collision is dissipative (restitution well below 1)
    EXPECT_LT(got.restitution, 0.95);
  }
}

TEST(DemCollision, WallRestitutionAndDurationMatchRk4) {
  HertzCoulomb::Params p;
  const double m = mass(r1);
  for (double v : {0.1, 0.5, 1.0, 2.0, 3.0}) {
    const Rk4Result ref = reference(p, m, v);
    const Measured got = dem_wall(p, v, ref.duration_s / 2000);
    EXPECT_NEAR(got.restitution, ref.restitution, 0.005 * ref.restitution) << "v=" << v;
    EXPECT_NEAR(got.duration_s, ref.duration_s, 0.005 * ref.duration_s) << "v=" << v;
  }
}

// The integration tries only the walls within reach of where a particle
// stood at the last rebuild. A particle that crosses the box (dozens of
// rebuilds) must meet each of the six walls exactly as one launched next to
// it does: same restitution, same contact time, to round-off.
TEST(DemCollision, EveryWallMetFromAfarAsFromNextToIt) {
  HertzCoulomb::Params p;
  const double v = 0.5, dt = 1e-6, box = 0.04;
  EngineConfig c = open_config(dt);
  for (int k = 0; k < 3; ++k) { c.container.lo[k] = 0; c.container.hi[k] = box; }
  c.container.floor = c.container.lid = c.container.side_x = c.container.side_y = true;
  c.skin = 2e-4;  // a rebuild every 0.2 mm of travel
  for (int slot = 0; slot < 6; ++slot) {
    const int axis = slot < 2 ? 2 : slot < 4 ? 0 : 1;
    const double sign = slot % 2 == 0 ? -1.0 : 1.0;  // towards lo or hi
    const auto launch = [&](double gap_m) {
      Engine<HertzCoulomb> e(c, p);
      ParticleArrays a;
      double x[3] = {0.5 * box, 0.5 * box, 0.5 * box}, u[3] = {0, 0, 0};
      x[axis] = sign < 0 ? r1 + gap_m : box - r1 - gap_m;
      u[axis] = sign * v;
      a.push(x[0], x[1], x[2], r1, u[0], u[1], u[2]);
      e.set_particles(a);
      const auto gap = [&] {
        const double q = axis == 0 ? e.particles().x[0] : axis == 1 ? e.particles().y[0] : e.particles().z[0];
        return sign < 0 ? q - r1 : box - r1 - q;
      };
      const auto speed = [&] {
        const auto q = e.particles();
        return axis == 0 ? q.vx[0] : axis == 1 ? q.vy[0] : q.vz[0];
      };
      // to the first touch, through the contact, and out
      int steps = 0;
      while (gap() > 0 && steps < 10000000) { e.run(1); ++steps; }
      const long long touched = e.stats().rebuilds;
      int contact = 0;
      while (gap() <= 0 && contact < 1000000) { e.run(1); ++contact; }
      return std::make_tuple(-speed() / (sign * v), contact, touched);
    };
    // half the box farther: 40,000 steps more of flight, the same phase on the step grid
    const auto [e_far, n_far, rebuilds_far] = launch(2e-5 + 40000 * v * dt);
    const auto [e_near, n_near, rebuilds_near] = launch(2e-5);
    EXPECT_GT(rebuilds_far, 40) << "slot " << slot;
    EXPECT_LT(rebuilds_near, 3) << "slot " << slot;
    EXPECT_GT(e_far, 0.5) << "slot " << slot << ": the particle bounced back";
    EXPECT_EQ(n_far, n_near) << "slot " << slot;
    EXPECT_NEAR(e_far, e_near, 1e-7) << "slot " << slot;  // the flight's round-off: 5e-9 here
  }
}

TEST(DemCollision, StudyTimeStepStillWithinHalfPercentAtHalfMeterPerSecond) {
  // the study's dt = 1e-5 s on the study's pair at 0.5 m/s (t_c / dt ~ 55)
  HertzCoulomb::Params p;
  const double m1 = mass(r1), m2 = mass(r2), meff = m1 * m2 / (m1 + m2);
  const Rk4Result ref = reference(p, meff, 0.5);
  const Measured got = dem_pair(p, 0.5, 1e-5);
  EXPECT_NEAR(got.restitution, ref.restitution, 0.01 * ref.restitution);
  EXPECT_NEAR(got.duration_s, ref.duration_s, 0.01 * ref.duration_s);
}

TEST(DemCollision, LinearSpringLawMatchesRk4) {
  LinearSpring::Params p;
  const double m1 = mass(r1), m2 = mass(r2), meff = m1 * m2 / (m1 + m2);
  for (double v : {0.2, 1.0}) {
    auto F = [&](double x, double xd) { return p.k_n * x + p.gamma_n * xd; };
    const double tc = LinearSpring::contact_duration(p, meff, 0, v);
    const Rk4Result ref = rk4_head_on(F, meff, v, tc / 200000);
    Engine<LinearSpring> e(open_config(tc / 2000), p);
    ParticleArrays a;
    a.push(0, 0, 0, r1, 0.5 * v, 0, 0);
    a.push(r1 + r2 + 1e-5, 0, 0, r2, -0.5 * v, 0, 0);
    e.set_particles(a);
    auto ov = [&] { const auto q = e.particles(); return r1 + r2 - (q.x[1] - q.x[0]); };
    auto vr = [&] { const auto q = e.particles(); return q.vx[1] - q.vx[0]; };
    const Measured got = measure(e, v, ov, vr);
    EXPECT_NEAR(got.restitution, ref.restitution, 0.005 * ref.restitution);
    EXPECT_NEAR(got.duration_s, ref.duration_s, 0.005 * ref.duration_s);
    // and the engine against the analytic linear damped oscillator (no clamp
    // reached for small zeta): e = exp(-zeta pi / sqrt(1 - zeta^2)),
    // t_c = pi / (omega sqrt(1 - zeta^2))
    const double zeta = p.gamma_n / (2 * std::sqrt(meff * p.k_n)), omega = std::sqrt(p.k_n / meff);
    EXPECT_NEAR(got.restitution, std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)), 0.02);
    EXPECT_NEAR(got.duration_s, M_PI / (omega * std::sqrt(1 - zeta * zeta)), 0.02 * got.duration_s);
  }
}

namespace {

// A small box of particles at random positions and velocities.
ParticleArrays random_gas(int n, double box, unsigned seed, double vmax) {
  Rng rng(seed);
  ParticleArrays a;
  const double a_sp = 0.0075;
  const int side = static_cast<int>(box / a_sp);
  for (int k = 0; a.size() < static_cast<std::size_t>(n) && k < side * side * side; ++k) {
    const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
    const double r = rng.uniform() < 0.5 ? r1 : r2;
    a.push(a_sp * (ix + 0.5), a_sp * (iy + 0.5), a_sp * (iz + 0.5), r, vmax * (2 * rng.uniform() - 1),
           vmax * (2 * rng.uniform() - 1), vmax * (2 * rng.uniform() - 1));
  }
  return a;
}

EngineConfig box_config(double box, double dt, int threads) {
  EngineConfig c;
  for (int k = 0; k < 3; ++k) { c.container.lo[k] = 0; c.container.hi[k] = box; }
  c.container.lid = true;
  c.dt = dt;
  c.threads = threads;
  return c;
}

double total_energy(const Engine<HertzCoulomb>& e) {
  const auto s = e.stats();
  return s.kinetic_J + s.potential_gravity_J + s.elastic_J;
}

}  // namespace

TEST(DemEnergy, ConservedWithoutDampingOrFriction) {
  HertzCoulomb::Params p;
  p.G_n = 0;
  p.mu_pp = 0;
  p.mu_bp = 0;
  const double box = 0.045;
  Engine<HertzCoulomb> e(box_config(box, 2e-6, 1), p);
  e.set_particles(random_gas(200, box, 7, 0.5));
  e.run(1);
  const double e0 = total_energy(e);
  const double ke0 = e.stats().kinetic_J;
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    e.run(500);
    worst = std::max(worst, std::fabs(total_energy(e) - e0));
  }
  // many collisions happened: the kinetic energy was exchanged with gravity and walls
  EXPECT_GT(e.stats().rebuilds, 5);
  EXPECT_LT(worst, 2e-3 * ke0) << "energy drift " << worst << " J of " << e0;
  // with damping on, the same gas loses energy
  HertzCoulomb::Params pd;
  pd.mu_pp = 0;
  pd.mu_bp = 0;
  Engine<HertzCoulomb> d(box_config(box, 2e-6, 1), pd);
  d.set_particles(random_gas(200, box, 7, 0.5));
  d.run(1);
  const double d0 = total_energy(d);
  d.run(50000);
  EXPECT_LT(total_energy(d), d0 - 0.05 * ke0);
}

TEST(DemFriction, SlidingSphereRollsAfterAnalyticTime) {
  // t_roll = 2 v0 / (7 mu g) for a solid sphere sliding on the floor; after
  // that v = 5/7 v0 and v = w r (rolling without slip).
  HertzCoulomb::Params p;
  EngineConfig c = box_config(1.0, 1e-5, 1);
  c.container.lid = false;
  Engine<HertzCoulomb> e(c, p);
  const double r = r1, g = 9.81, mu = p.mu_pp, v0 = 0.3;
  // resting overlap m g = k delta^1.5
  const double m = mass(r), delta = std::pow(m * g / p.k, 2.0 / 3.0);
  ParticleArrays a;
  a.push(0.1, 0.5, r - delta, r, v0, 0, 0);
  e.set_particles(a);
  const double t_an = 2 * v0 / (7 * mu * g);
  double t_roll = NAN;
  for (int s = 0; s < 20000; ++s) {
    e.run(1);
    const auto q = e.particles();
    const double slip = q.vx[0] - q.wy[0] * (r - 0.5 * delta);  // contact point speed (lever r - delta/2)
    if (std::isnan(t_roll) && slip < 1e-3 * v0) t_roll = e.time_s();
  }
  ASSERT_FALSE(std::isnan(t_roll));
  EXPECT_NEAR(t_roll, t_an, 0.02 * t_an);
  const auto q = e.particles();
  EXPECT_NEAR(q.vx[0], 5.0 / 7.0 * v0, 0.01 * v0);
}

TEST(DemBodies, ForceAndTorqueBalanceNewtonThirdLaw) {
  // particles pressed against a sphere, a box and a segment prism; the loads
  // on the bodies plus the momentum change of the particles over one step must
  // cancel (linear and angular, about the origin).
  HertzCoulomb::Params p;
  EngineConfig c = open_config(1e-6);
  for (int shape = 0; shape < 3; ++shape) {
    Engine<HertzCoulomb> e(c, p);
    BodyState b;
    b.shape = shape;
    b.radius = 0.02;
    b.half[0] = 0.03; b.half[1] = 0.01; b.half[2] = 0.015;
    b.length = 0.05; b.width = 0.028; b.height = 0.054;
    const double ang = 0.4;
    b.q[0] = std::cos(ang / 2); b.q[1] = 0.3 * std::sin(ang / 2); b.q[2] = 0.4 * std::sin(ang / 2);
    b.q[3] = std::sqrt(1 - 0.25) * std::sin(ang / 2);
    b.pos[0] = 0.01; b.pos[1] = -0.02; b.pos[2] = 0.005;
    b.v[0] = 0.1; b.w[2] = 2.0; b.w[0] = -1.0;
    // particles scattered around the body: some touch it
    Rng rng(3 + shape);
    ParticleArrays a;
    double m[9];
    scincus::dem::detail::quat_to_matrix(b.q, m);
    for (int k = 0; a.size() < 150 && k < 2000000; ++k) {
      const double x = b.pos[0] + 0.09 * (2 * rng.uniform() - 1), y = b.pos[1] + 0.09 * (2 * rng.uniform() - 1),
                   z = b.pos[2] + 0.09 * (2 * rng.uniform() - 1);
      const double rel[3] = {x - b.pos[0], y - b.pos[1], z - b.pos[2]};
      const double pl[3] = {m[0] * rel[0] + m[3] * rel[1] + m[6] * rel[2], m[1] * rel[0] + m[4] * rel[1] + m[7] * rel[2],
                            m[2] * rel[0] + m[5] * rel[1] + m[8] * rel[2]};
      double nl[3];
      const double dist = scincus::dem::detail::shape_distance(b, pl, nl);
      if (dist < r1 - 2e-4 || dist > r1 + 1e-4) continue;  // near the surface: most touch it
      bool clash = false;
      for (std::size_t i = 0; i < a.size() && !clash; ++i)
        clash = std::hypot(a.x[i] - x, a.y[i] - y, a.z[i] - z) < 2 * r2 + 1e-4;
      if (!clash) a.push(x, y, z, r1, 0.2 * (2 * rng.uniform() - 1), 0.1, 0, 5, -3, 2);
    }
    e.set_particles(a);
    e.set_bodies({b});
    const auto before = e.particles();
    e.run(1);
    const auto after = e.particles();
    const BodyLoad L = e.body_loads()[0];
    ASSERT_GT(L.contacts, 50) << "shape " << shape;
    double P[3] = {0, 0, 0}, Lang[3] = {0, 0, 0}, Fmag = 0;
    for (std::size_t i = 0; i < after.size(); ++i) {
      const double m = mass(after.radius[i]), I = 0.4 * m * after.radius[i] * after.radius[i];
      const double dv[3] = {after.vx[i] - before.vx[i], after.vy[i] - before.vy[i], after.vz[i] - before.vz[i]};
      const double dw[3] = {after.wx[i] - before.wx[i], after.wy[i] - before.wy[i], after.wz[i] - before.wz[i]};
      const double x[3] = {before.x[i], before.y[i], before.z[i]};  // forces act at positions of time t
      double F[3], tq[3];
      for (int k = 0; k < 3; ++k) { F[k] = m * dv[k] / c.dt; tq[k] = I * dw[k] / c.dt; P[k] += F[k]; }
      Lang[0] += x[1] * F[2] - x[2] * F[1] + tq[0];
      Lang[1] += x[2] * F[0] - x[0] * F[2] + tq[1];
      Lang[2] += x[0] * F[1] - x[1] * F[0] + tq[2];
      Fmag += std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
    }
    // body load about its centre -> about the origin
    const double bt[3] = {L.torque[0] + b.pos[1] * L.force[2] - b.pos[2] * L.force[1],
                          L.torque[1] + b.pos[2] * L.force[0] - b.pos[0] * L.force[2],
                          L.torque[2] + b.pos[0] * L.force[1] - b.pos[1] * L.force[0]};
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(P[k] + L.force[k], 0, 1e-9 * Fmag) << "shape " << shape << " axis " << k;
      EXPECT_NEAR(Lang[k] + bt[k], 0, 1e-9 * Fmag * 0.1) << "shape " << shape << " axis " << k;
    }
    EXPECT_GT(std::sqrt(L.torque[0] * L.torque[0] + L.torque[1] * L.torque[1] + L.torque[2] * L.torque[2]), 0);
  }
}

TEST(DemBodies, ShapeDistances) {
  using scincus::dem::detail::shape_distance;
  BodyState pr;
  pr.shape = 2;
  pr.length = 0.06; pr.width = 0.028; pr.height = 0.054;
  double n[3];
  const double side[3] = {0.01, 0.02, 0.0};  // beside the straight part
  EXPECT_NEAR(shape_distance(pr, side, n), 0.02 - 0.014, 1e-15);
  EXPECT_NEAR(n[1], 1, 1e-15);
  const double end[3] = {0.03 + 0.02, 0.0, 0.01};  // beyond the end half-disc
  EXPECT_NEAR(shape_distance(pr, end, n), 0.02 - 0.014, 1e-15);
  EXPECT_NEAR(n[0], 1, 1e-15);
  const double top[3] = {0.0, 0.0, 0.03};
  EXPECT_NEAR(shape_distance(pr, top, n), 0.003, 1e-15);
  EXPECT_NEAR(n[2], 1, 1e-15);
  const double rim[3] = {0.03 + 0.014 + 0.003, 0.0, 0.027 + 0.004};
  EXPECT_NEAR(shape_distance(pr, rim, n), 0.005, 1e-15);
  BodyState bx;
  bx.shape = 1;
  bx.half[0] = 0.1; bx.half[1] = 0.2; bx.half[2] = 0.3;
  const double in[3] = {0.09, 0.0, 0.0};
  EXPECT_NEAR(shape_distance(bx, in, n), -0.01, 1e-15);
  EXPECT_NEAR(n[0], 1, 1e-15);
  const double corner[3] = {0.13, 0.24, 0.0};
  EXPECT_NEAR(shape_distance(bx, corner, n), 0.05, 1e-15);
}

namespace {
ParticleArrays run_bed(int threads, int steps) {
  HertzCoulomb::Params p;
  BedSpec s;
  s.container.hi[0] = 0.06; s.container.hi[1] = 0.05; s.container.hi[2] = 1;
  s.fill_depth = 0.03;
  ParticleArrays a = pour(s);
  EngineConfig c;
  c.container = s.container;
  c.threads = threads;
  Engine<HertzCoulomb> e(c, p);
  e.set_particles(a);
  e.run(steps);
  return e.particles();
}
}  // namespace

TEST(DemThreads, BitIdenticalForSameThreadsAndRoundOffAcrossThreads) {
  const int steps = 6000;  // 0.06 s: particles fall and collide
  const ParticleArrays a = run_bed(2, steps), b = run_bed(2, steps), c = run_bed(1, steps);
  ASSERT_GT(a.size(), 300u);
  double dmax = 0, moved = 0;
  const ParticleArrays p0 = [] { BedSpec s; s.container.hi[0] = 0.06; s.container.hi[1] = 0.05; s.fill_depth = 0.03; return pour(s); }();
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]);
    ASSERT_EQ(a.vz[i], b.vz[i]);
    ASSERT_EQ(a.wx[i], b.wx[i]);
    dmax = std::max({dmax, std::fabs(a.x[i] - c.x[i]), std::fabs(a.y[i] - c.y[i]), std::fabs(a.z[i] - c.z[i])});
    moved = std::max(moved, std::fabs(a.z[i] - p0.z[i]));
  }
  EXPECT_GT(moved, 0.005);
  EXPECT_LT(dmax, 1e-9);
}

TEST(DemFaults, TooCoarseStepBlowsUpIntoSimulationError) {
  HertzCoulomb::Params p;
  ParticleArrays a;
  a.push(0, 0, 0, r1);
  a.push(2 * r1 - 2e-3, 0, 0, r1);  // created deeply overlapping: explosive repulsion
  EngineConfig c = open_config(1e-5);
  c.max_speed = 5;
  Engine<HertzCoulomb> f(c, p);
  f.set_particles(a);
  EXPECT_THROW(f.run(100), scincus::SimulationError);
  EngineConfig w = box_config(0.05, 1e-5, 1);
  Engine<HertzCoulomb> g(w, p);
  ParticleArrays out;
  out.push(0.025, 0.025, 0.025, r1, 0, 0, 0);
  out.push(0.2, 0.025, 0.025, r1, 0, 0, 0);  // outside the container
  g.set_particles(out);
  try {
    g.run(1);
    FAIL() << "no fault";
  } catch (const scincus::SimulationError& ex) {
    EXPECT_NE(std::string(ex.what()).find("left the container"), std::string::npos) << ex.what();
  }
}

// A small bed to pour: 6 x 5 cm, filled 3 cm deep.
BedSpec small_bed() {
  BedSpec s;
  s.container.hi[0] = 0.06; s.container.hi[1] = 0.05; s.container.hi[2] = 1;
  s.fill_depth = 0.03;
  return s;
}

TEST(DemState, SavedAndLoadedEngineContinuesBitIdentically) {
  HertzCoulomb::Params p;
  const BedSpec s = small_bed();
  EngineConfig c;
  c.container = s.container;
  c.threads = 2;
  Engine<HertzCoulomb> a(c, p), b(c, p);
  a.set_particles(pour(s));
  a.run(2500);  // falling and colliding: the list has been rebuilt and re-sorted
  scincus::StateWriter out;
  a.save_state(out);
  scincus::StateReader in(out.buffer().data(), out.buffer().size(), "test");
  b.load_state(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_GT(a.rebuilds(), 1);
  a.run(2500);
  b.run(2500);
  const ParticleArrays x = a.particles(), y = b.particles();
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(x.x[i], y.x[i]) << i;
    ASSERT_EQ(x.vz[i], y.vz[i]) << i;
    ASSERT_EQ(x.wy[i], y.wy[i]) << i;
  }
  EXPECT_EQ(a.time_s(), b.time_s());
  EXPECT_EQ(a.rebuilds(), b.rebuilds());
}

// The view other plugins read (BedView, memory order, strided into the
// engine's particle records) gives every quantity of every particle as the
// engine's own copy in id order does, after the sort has moved them.
TEST(DemState, ViewGivesEveryQuantityOfEveryParticle) {
  HertzCoulomb::Params p;
  const BedSpec s = small_bed();
  EngineConfig c;
  c.container = s.container;
  Engine<HertzCoulomb> e(c, p);
  e.set_particles(pour(s));
  e.run(1500);
  ASSERT_GT(e.rebuilds(), 1);
  const ParticleArrays q = e.particles();
  const BedView v = e.view();
  ASSERT_EQ(v.count, static_cast<int>(q.size()));
  int moved = 0;
  for (int i = 0; i < v.count; ++i) {
    const int k = v.id[i];
    ASSERT_GE(k, 0);
    ASSERT_LT(k, v.count);
    moved += k != i;
    const double got[10] = {v.x_at(i), v.y_at(i), v.z_at(i), v.radius_at(i), v.vx_at(i),
                            v.vy_at(i), v.vz_at(i), v.wx_at(i), v.wy_at(i), v.wz_at(i)};
    const double want[10] = {q.x[k], q.y[k], q.z[k], q.radius[k], q.vx[k], q.vy[k], q.vz[k], q.wx[k], q.wy[k], q.wz[k]};
    for (int c2 = 0; c2 < 10; ++c2) ASSERT_EQ(got[c2], want[c2]) << "particle " << k << " quantity " << c2;
  }
  EXPECT_GT(moved, 0);  // the sort has moved particles: memory order is not id order
}

TEST(DemState, NonFiniteParticleStateIsRefused) {
  HertzCoulomb::Params p;
  Engine<HertzCoulomb> a(open_config(1e-5), p), b(open_config(1e-5), p);
  ParticleArrays two;
  two.push(0, 0, 0, r1);
  two.push(0.01, 0, NAN, r1);
  a.set_particles(two);
  scincus::StateWriter out;
  a.save_state(out);
  scincus::StateReader in(out.buffer().data(), out.buffer().size(), "test");
  try {
    b.load_state(in);
    FAIL() << "accepted a NaN position";
  } catch (const scincus::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}
