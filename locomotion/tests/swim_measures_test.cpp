// The swim and torque measures on synthetic inputs (scincus/locomotion/swim.h): the torque's
// Fourier component at the gait frequency and what it leaves (a sine with a
// few one-sample spikes gives the sine's amplitude, which the half-range
// does not), the per-cycle standard error, and the gap between a robot
// segment at a known pose and the walls of a known container.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "scincus/locomotion/swim.h"

namespace {

using scincus::HarmonicFit;
using scincus::kPi;
using scincus::Pose;
using scincus::Quat;
using scincus::Shape;
using scincus::ShapeKind;
using scincus::Vec3;
using scincus::WallClearance;

constexpr double kF = 1.0;  // Hz

// Samples every dt_s over [0, duration_s] (both ends), as the sensor takes
// them over the measured window.
HarmonicFit fit_of(double dt_s, double duration_s, double (*signal)(double), double* lo = nullptr,
                   double* hi = nullptr, const std::vector<std::pair<long long, double>>& spikes = {}) {
  HarmonicFit fit;
  const long long steps = std::llround(duration_s / dt_s);
  double mn = INFINITY, mx = -INFINITY;
  for (long long i = 0; i <= steps; ++i) {
    const double t = i * dt_s;
    double y = signal(t);
    for (const auto& s : spikes)
      if (s.first == i) y += s.second;
    mn = std::min(mn, y);
    mx = std::max(mx, y);
    fit.add(2 * kPi * kF * t, y);
  }
  if (lo) *lo = mn;
  if (hi) *hi = mx;
  return fit;
}

double torque(double t) { return 0.05 + 0.6 * std::sin(2 * kPi * kF * t + 0.7); }
double torque_with_harmonic(double t) { return torque(t) + 0.1 * std::sin(3 * 2 * kPi * kF * t + 0.2); }

TEST(SwimMeasures, PureSineGivesItsAmplitudeAndNoRipple) {
  // A window that is not whole cycles, sampled at a step unrelated to the period.
  const HarmonicFit::Result r = fit_of(1.3e-3, 2.37, torque).solve();
  EXPECT_NEAR(r.amplitude, 0.6, 1e-12);
  EXPECT_NEAR(r.mean, 0.05, 1e-12);
  EXPECT_LT(r.residual_rms, 1e-6 * 0.6);
  // The reduced swim's step over two cycles: 100,001 samples.
  const HarmonicFit::Result s = fit_of(2e-5, 2.0, torque).solve();
  EXPECT_NEAR(s.amplitude, 0.6, 1e-11);
  EXPECT_LT(s.residual_rms, 1e-6 * 0.6);
  EXPECT_EQ(s.samples, 100001);
}

TEST(SwimMeasures, SineWithSpikesGivesTheSineNotTheHalfRange) {
  // Four one-sample spikes of 4-7 times the amplitude, as the contact forces
  // put on the joint torque of a coarse bed.
  const std::vector<std::pair<long long, double>> spikes = {{12345, 3.0}, {40001, -2.5}, {70707, 4.0}, {99000, -3.0}};
  double lo, hi;
  const HarmonicFit::Result r = fit_of(2e-5, 2.0, torque, &lo, &hi, spikes).solve();
  EXPECT_NEAR(r.amplitude, 0.6, 1e-3 * 0.6);  // bias at most sum|spike| * 2 / n = 2.5e-4
  const double half_range = 0.5 * (hi - lo);
  EXPECT_GT(half_range, 3.0);  // what the half-range reported
  EXPECT_GT(std::fabs(half_range - 0.6), 100 * std::fabs(r.amplitude - 0.6));
  // The spikes are what the ripple holds: sqrt(sum spike^2 / n).
  EXPECT_NEAR(r.residual_rms, std::sqrt((9.0 + 6.25 + 16.0 + 9.0) / 100001), 2e-3);
}

TEST(SwimMeasures, RippleIsTheRmsOfWhatTheFundamentalLeaves) {
  // A third harmonic of 0.1 over whole cycles: its RMS is 0.1 / sqrt(2). The
  // window holds both of its ends (one sample more than whole cycles), so
  // the harmonic leaks into the fit by about 0.1 / n = 5e-6.
  const HarmonicFit::Result r = fit_of(1e-4, 2.0, torque_with_harmonic).solve();
  EXPECT_NEAR(r.amplitude, 0.6, 1e-5);
  EXPECT_NEAR(r.residual_rms, 0.1 / std::sqrt(2.0), 1e-5);
}

TEST(SwimMeasures, FitNeedsSamplesAtSeveralPhases) {
  HarmonicFit few;
  few.add(0.0, 1.0);
  few.add(1.0, 2.0);
  EXPECT_TRUE(std::isnan(few.solve().amplitude));
  HarmonicFit one_phase;
  for (int i = 0; i < 10; ++i) one_phase.add(0.5, 1.0 + i);
  EXPECT_TRUE(std::isnan(one_phase.solve().amplitude));
  EXPECT_TRUE(std::isnan(HarmonicFit{}.solve().residual_rms));
}

TEST(SwimMeasures, PerCycleMeanAndStandardError) {
  auto two = scincus::mean_and_standard_error({0.60, 0.62});
  EXPECT_NEAR(two.mean, 0.61, 1e-15);
  EXPECT_NEAR(two.se, 0.01, 1e-15);  // sd = 0.01 sqrt(2), se = sd / sqrt(2)
  auto four = scincus::mean_and_standard_error({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(four.mean, 2.5);
  EXPECT_NEAR(four.se, std::sqrt(5.0 / 3.0) / 2.0, 1e-15);
  auto one = scincus::mean_and_standard_error({0.6});
  EXPECT_DOUBLE_EQ(one.mean, 0.6);
  EXPECT_TRUE(std::isnan(one.se));
  auto none = scincus::mean_and_standard_error({});
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.se));
}

Shape study_segment() {
  Shape s;
  s.kind = ShapeKind::SegmentPrism;
  s.length_m = 0.48 / 7;
  s.width_m = 0.028;
  s.height_m = 0.054;
  return s;
}

scincus::ContainerWalls box_1_by_04() {
  scincus::ContainerWalls w;
  w.hi_m[0] = 1.0;
  w.hi_m[1] = 0.4;
  w.hi_m[2] = 0.0;  // open top
  w.mean_diameter_m = 0.01174;
  return w;
}

TEST(SwimMeasures, ClearanceOfAYawedSegmentInAKnownContainer) {
  const Shape s = study_segment();
  Pose pose;
  pose.position_m = Vec3(0.3, 0.2, 0.05);
  const double yaw = 30 * kPi / 180;
  pose.orientation = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  const WallClearance w = scincus::wall_clearance(box_1_by_04(), s, pose);
  const double r = 0.014, hl = 0.5 * s.length_m;
  // Upright: the plan is a stadium, its ends' discs set the extremes.
  EXPECT_NEAR(w.gap_m[WallClearance::kXMin], 0.3 - hl * std::cos(yaw) - r, 1e-15);
  EXPECT_NEAR(w.gap_m[WallClearance::kXMax], 1.0 - 0.3 - hl * std::cos(yaw) - r, 1e-15);
  EXPECT_NEAR(w.gap_m[WallClearance::kYMin], 0.2 - hl * std::sin(yaw) - r, 1e-15);
  EXPECT_NEAR(w.gap_m[WallClearance::kYMax], 0.4 - 0.2 - hl * std::sin(yaw) - r, 1e-15);
  EXPECT_NEAR(w.gap_m[WallClearance::kFloor], 0.05 - 0.027, 1e-15);
  EXPECT_EQ(w.closest(), WallClearance::kFloor);
  EXPECT_NEAR(w.min_m(), 0.023, 1e-15);
  // Walls that are off do not count.
  scincus::ContainerWalls open = box_1_by_04();
  open.floor = false;
  open.side_y = false;
  const WallClearance o = scincus::wall_clearance(open, s, pose);
  EXPECT_EQ(o.closest(), WallClearance::kXMin);
  EXPECT_TRUE(std::isinf(o.gap_m[WallClearance::kFloor]));
}

TEST(SwimMeasures, ClearanceIsExactForAnyOrientation) {
  // Against the lowest of many points on the segment's outline (its four end
  // circles hold every extreme of the convex prism), for random poses.
  const Shape s = study_segment();
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    Pose pose;
    pose.position_m = Vec3(0.5, 0.2, 0.1) + 0.05 * Vec3(u(rng), u(rng), u(rng));
    pose.orientation = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Vec3 d = Vec3(u(rng), u(rng), u(rng)).normalized();
    double lowest = INFINITY;
    for (int end = -1; end <= 1; end += 2)
      for (int top = -1; top <= 1; top += 2)
        for (int k = 0; k < 20000; ++k) {
          const double a = 2 * kPi * k / 20000;
          const Vec3 local(end * 0.5 * s.length_m + 0.5 * s.width_m * std::cos(a), 0.5 * s.width_m * std::sin(a),
                           top * 0.5 * s.height_m);
          lowest = std::min(lowest, pose.to_world(local).dot(d));
        }
    EXPECT_NEAR(scincus::shape_min_along(s, pose, d), lowest, 1e-9) << trial;
  }
  // A segment lying on its side: the disc's edge is its lowest point.
  Pose side;
  side.position_m = Vec3(0.5, 0.2, 0.1);
  side.orientation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));
  EXPECT_NEAR(scincus::wall_clearance(box_1_by_04(), s, side).gap_m[WallClearance::kFloor], 0.1 - 0.014, 1e-15);
}

TEST(SwimMeasures, ClearanceOfSpheresAndBoxes) {
  Shape sphere;
  sphere.kind = ShapeKind::Sphere;
  sphere.radius_m = 0.03;
  Pose p;
  p.position_m = Vec3(0.95, 0.1, 0.2);
  EXPECT_NEAR(scincus::wall_clearance(box_1_by_04(), sphere, p).min_m(), 0.02, 1e-15);
  Shape box;
  box.kind = ShapeKind::Box;
  box.half_extents_m = Vec3(0.1, 0.02, 0.01);
  p.position_m = Vec3(0.5, 0.2, 0.3);
  p.orientation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));  // long side along y
  const WallClearance w = scincus::wall_clearance(box_1_by_04(), box, p);
  EXPECT_NEAR(w.gap_m[WallClearance::kYMin], 0.1, 1e-12);
  EXPECT_NEAR(w.gap_m[WallClearance::kXMax], 0.48, 1e-12);
  EXPECT_NEAR(w.gap_m[WallClearance::kFloor], 0.29, 1e-12);
}

TEST(SwimMeasures, SwimEnvelopeOfAStraightAndAWavingChain) {
  scincus::GaitInfo gait;
  gait.present = true;
  gait.frequency_hz = 1;
  const double seg = 0.48 / 7;
  auto straight = scincus::predict_swim_envelope(gait, 7, seg, 0.028);
  EXPECT_NEAR(straight.wavelength_m, 0.48, 1e-12);
  EXPECT_NEAR(straight.lateral_m, 0.014, 1e-15);
  EXPECT_NEAR(straight.ahead_m, 0.254, 1e-12);
  gait.amplitude_rad = 0.9;
  auto wave = scincus::predict_swim_envelope(gait, 7, seg, 0.028);
  EXPECT_LT(wave.wavelength_m, 0.48);
  EXPECT_GT(wave.wavelength_m, 0.25);
  EXPECT_GT(wave.lateral_m, 0.05);
  EXPECT_LT(wave.lateral_m, 0.24);
  EXPECT_LT(wave.ahead_m, 0.254);
}

}  // namespace
