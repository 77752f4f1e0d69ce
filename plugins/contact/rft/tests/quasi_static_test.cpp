// The quasi-static RFT swimmer against analytic limits and symmetries.
#include <gtest/gtest.h>

#include <cmath>

#include "rft_test_law.h"

#include "contact/rft/quasi_static.h"
#include <scincus/locomotion/wave_shape.h>

using namespace scincus;
using namespace scincus::rft;

namespace {
PlaneLaw granular() { return test::sample_granular_law(); }

QsResult swim(const PlaneLaw& law, int segments = 7, double f = 0.5, bool mirrored = false,
              double A_over_lambda = 0.2, int elements = 8) {
  ChainBody body;
  body.segments = segments;
  body.elements_per_segment = elements;
  WaveGait g;
  g.amplitude_rad = calibrate_amplitude_rad(A_over_lambda, segments, 1.0);
  g.frequency_hz = f;
  g.mirrored = mirrored;
  return QuasiStaticSwimmer(body, g, law).solve_cycle();
}
}  // namespace

TEST(QuasiStatic, NetForceAndTorqueZeroAtEveryInstant) {
  const QsResult r = swim(granular());
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.instants.size(), 65u);
  for (const QsInstant& q : r.instants) {
    ASSERT_GT(q.drag_scale_N, 0.0);
    EXPECT_LT(q.net_force_N / q.drag_scale_N, 1e-8) << "t = " << q.t_s;
    EXPECT_LT(q.net_torque_N_m / (q.drag_scale_N * 0.48), 1e-8) << "t = " << q.t_s;
  }
  // The solution is not trivially zero: the body moves forward.
  EXPECT_GT(r.forward_speed_m_s, 0.0);
  EXPECT_GT(r.wave_efficiency, 0.1);
  EXPECT_LT(r.wave_efficiency, 1.0);
}

TEST(QuasiStatic, IsotropicDragGivesNoNetMotion) {
  // Drag of one magnitude in every direction (C_S = C_L = 0): an undulating
  // body has no thrust (thrust needs drag anisotropy). With linear (viscous)
  // isotropic drag the centroid would not move at all; this rate-independent
  // (Coulomb-like) isotropic law leaves a small backward drift, converged at
  // eta = -0.0065 for N = 7 (-0.0073 for N = 48), against 0.45 with the
  // granular anisotropy below.
  PlaneLaw iso;
  iso.C_F_N_m = 50.0;
  const QsResult r = swim(iso);
  EXPECT_LT(r.max_relative_force, 1e-6);
  EXPECT_LT(std::abs(r.wave_efficiency), 0.01);
  EXPECT_LT(std::abs(r.wave_efficiency), 0.05 * swim(granular()).wave_efficiency);
  EXPECT_NEAR(r.lateral_speed_m_s, 0.0, 1e-9);
}

TEST(QuasiStatic, RigidTubeLimitGivesEtaNearOne) {
  // Almost no resistance along the axis, a huge yield-like resistance across
  // it: the body slides along its own track, eta -> 1 (a smooth body; the
  // 7-segment chain's corners cut the track, so it stays below).
  PlaneLaw tube;
  tube.C_S_N_m = 1000.0;
  tube.gamma = 1000.0;
  tube.C_F_N_m = 1e-3;
  const QsResult smooth = swim(tube, 96, 0.5, false, 0.2, 2);
  EXPECT_LT(smooth.max_relative_force, 1e-6);
  // 1 within the wavelength's definition: the swim summary's lambda is the
  // instantaneous head-to-tail extent, a little shorter than the track's
  // period, so the tube limit reads 1.005.
  EXPECT_NEAR(smooth.wave_efficiency, 1.0, 0.01);
  // Less anisotropy, less efficiency.
  const QsResult g = swim(granular(), 96, 0.5, false, 0.2, 2);
  EXPECT_LT(g.wave_efficiency, smooth.wave_efficiency - 0.1);
}

TEST(QuasiStatic, MirroredGaitGivesTheSameSpeed) {
  const QsResult a = swim(granular(), 7, 0.5, false), b = swim(granular(), 7, 0.5, true);
  EXPECT_NEAR(a.forward_speed_m_s, b.forward_speed_m_s, 1e-9 * std::abs(a.forward_speed_m_s) + 1e-12);
  EXPECT_NEAR(a.wave_efficiency, b.wave_efficiency, 1e-9);
  // Over a whole cycle the symmetric gait neither turns nor drifts sideways.
  EXPECT_NEAR(a.rotation_per_cycle_rad, 0.0, 1e-8);
  EXPECT_NEAR(a.lateral_speed_m_s / a.forward_speed_m_s, 0.0, 1e-6);
}

TEST(QuasiStatic, RateIndependentAndScaleFree) {
  // Granular drag does not depend on speed: eta is the same at every
  // frequency and the speed scales with f; scaling all coefficients changes
  // nothing.
  const QsResult slow = swim(granular(), 7, 0.25), fast = swim(granular(), 7, 1.0);
  EXPECT_NEAR(slow.wave_efficiency, fast.wave_efficiency, 1e-8);
  EXPECT_NEAR(fast.forward_speed_m_s / slow.forward_speed_m_s, 4.0, 1e-7);
  PlaneLaw big = granular();
  big.C_S_N_m *= 10;
  big.C_F_N_m *= 10;
  big.C_L_N_m *= 10;
  EXPECT_NEAR(swim(big).wave_efficiency, slow.wave_efficiency, 1e-8);
}

TEST(QuasiStatic, MoreAnisotropyMoreEfficiency) {
  PlaneLaw a = granular(), b = granular();
  b.C_S_N_m *= 3;  // more resistance across the body
  EXPECT_GT(swim(b).wave_efficiency, swim(a).wave_efficiency + 0.02);
}

TEST(QuasiStatic, ConvergesAsTheBodyGetsSmooth) {
  const double e48 = swim(granular(), 48, 0.5, false, 0.2, 2).wave_efficiency;
  const double e96 = swim(granular(), 96, 0.5, false, 0.2, 2).wave_efficiency;
  const double e7 = swim(granular(), 7).wave_efficiency;
  EXPECT_NEAR(e48, e96, 5e-3);
  EXPECT_GT(std::abs(e7 - e96), std::abs(e48 - e96));
}

TEST(QuasiStatic, MeasuresTheWaveLikeTheSwimSummary) {
  const QsResult r = swim(granular());
  EXPECT_NEAR(r.A_over_lambda, 0.2, 1e-6);  // the calibration target
  EXPECT_GT(r.wavelength_m, 0.3);
  EXPECT_LT(r.wavelength_m, 0.48);
  EXPECT_NEAR(r.wave_speed_m_s, 0.5 * r.wavelength_m, 1e-12);
  EXPECT_NEAR(r.body_lengths_per_cycle, r.forward_speed_m_s / 0.5 / 0.48, 1e-12);
}

TEST(QuasiStatic, RejectsAMediumWithoutDrag) {
  ChainBody body;
  WaveGait g;
  EXPECT_THROW(QuasiStaticSwimmer(body, g, PlaneLaw{}), std::invalid_argument);
}

namespace {
QsResult swim_with_memory(double memory_m, double f = 1.0, int segments = 7, bool along = false) {
  ChainBody body;
  body.segments = segments;
  WaveGait g;
  g.amplitude_rad = calibrate_amplitude_rad(0.2, segments, 1.0);
  g.frequency_hz = f;
  QsOptions o;
  o.memory_m = memory_m;
  o.memory_along = along;
  return QuasiStaticSwimmer(body, g, granular(), o).solve_cycle();
}
}  // namespace

// A memory over a vanishing travel is the law itself; the march still runs.
TEST(QuasiStaticMemory, NoTravelNoMemory) {
  const QsResult plain = swim_with_memory(0.0);
  const QsResult tiny = swim_with_memory(1e-7);
  EXPECT_EQ(plain.cycles, 1);
  EXPECT_GE(tiny.cycles, 2);
  EXPECT_NEAR(tiny.wave_efficiency, plain.wave_efficiency, 1e-6);
  EXPECT_NEAR(swim_with_memory(1e-7, 1.0, 7, true).wave_efficiency, plain.wave_efficiency, 1e-6);
  for (int j = 0; j < 7; ++j)
    EXPECT_NEAR(tiny.segment_force_across_abs_N[j], plain.segment_force_across_abs_N[j],
                1e-5 * plain.segment_force_across_abs_N[j]);
}

// The memory is a travel and the law is rate-independent: the swim is the
// same at any frequency (a memory in time would not be).
TEST(QuasiStaticMemory, ATravelMemoryIsRateIndependent) {
  for (bool along : {false, true}) {
    const QsResult slow = swim_with_memory(0.025, 0.5, 7, along), fast = swim_with_memory(0.025, 2.0, 7, along);
    ASSERT_TRUE(slow.converged && fast.converged);
    EXPECT_NEAR(slow.wave_efficiency, fast.wave_efficiency, 1e-6) << "along " << along;
    EXPECT_NEAR(slow.forward_speed_m_s * 4.0, fast.forward_speed_m_s, 1e-6) << "along " << along;
  }
}

// The marched cycle repeats: the forces across at its end are those at its
// start, and every instant balances as without memory.
TEST(QuasiStaticMemory, TheMarchedCycleRepeatsAndBalances) {
  const QsResult r = swim_with_memory(0.03);
  ASSERT_TRUE(r.converged);
  ASSERT_LT(r.cycles, 40);
  const QsInstant &first = r.instants.front(), &last = r.instants.back();
  ASSERT_EQ(first.element_across_N_m.size(), last.element_across_N_m.size());
  double scale = 0.0;
  for (double f : first.element_across_N_m) scale = std::max(scale, std::abs(f));
  ASSERT_GT(scale, 0.0);
  for (size_t i = 0; i < first.element_across_N_m.size(); ++i)
    EXPECT_NEAR(first.element_across_N_m[i], last.element_across_N_m[i], 1e-4 * scale) << "element " << i;
  for (const QsInstant& q : r.instants) EXPECT_LT(q.net_force_N / q.drag_scale_N, 1e-8) << "t = " << q.t_s;
}

// The bed's force across lagging the motion takes from the thrust: the
// longer the memory, the lower eta (and the harder the body slips sideways).
TEST(QuasiStaticMemory, LongerMemoryLowerEta) {
  const double e0 = swim_with_memory(0.0).wave_efficiency;
  const double e1 = swim_with_memory(0.01).wave_efficiency;
  const double e2 = swim_with_memory(0.025).wave_efficiency;
  const double e3 = swim_with_memory(0.05).wave_efficiency;
  EXPECT_LT(e1, e0);
  EXPECT_LT(e2, e1);
  EXPECT_LT(e3, e2);
  EXPECT_GT(e3, 0.0);
}

TEST(QuasiStaticMemory, NegativeMemoryIsRefused) {
  ChainBody body;
  WaveGait g;
  QsOptions o;
  o.memory_m = -0.01;
  EXPECT_THROW(QuasiStaticSwimmer(body, g, granular(), o), std::invalid_argument);
}
