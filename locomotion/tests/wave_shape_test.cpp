// The travelling wave's shape and its calibration: the prescribed shape has
// the target A/lambda.
#include <gtest/gtest.h>
#include <scincus/locomotion/swim.h>
#include <scincus/locomotion/wave_shape.h>

#include <algorithm>
#include <cmath>


namespace {

using scincus::calibrate_amplitude_rad;
using scincus::prescribed_A_over_lambda;

TEST(WaveShape, MeasuresAnAnalyticSine) {
  // y = A sin(2 pi x / lambda + phase) over one wavelength, at any phase.
  for (double phase : {0.0, 0.7, 2.0}) {
    std::vector<Eigen::Vector2d> pts;
    const double A = 0.03, lambda = 0.25;
    for (int i = 0; i <= 400; ++i) {
      double x = -lambda * i / 400.0;
      pts.emplace_back(x, A * std::sin(2 * M_PI * x / lambda + phase) - A * std::sin(phase));
    }
    scincus::WaveShape s = scincus::measure_wave_shape(pts, 1.0);
    EXPECT_NEAR(s.wavelength_m, lambda, 1e-12);
    EXPECT_NEAR(s.amplitude_m, A, 1e-9) << phase;
  }
}

TEST(WaveShape, ExcursionOfASineIsItsAmplitudeAndSeesASpikeTheFitDoesNot) {
  const double A = 0.03, lambda = 0.25;
  for (double phase : {0.0, 0.7, 2.0}) {
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i <= 400; ++i) {
      double x = -lambda * i / 400.0;
      pts.emplace_back(x, A * std::sin(2 * M_PI * x / lambda + phase) - A * std::sin(phase));
    }
    EXPECT_NEAR(scincus::measure_wave_shape(pts, 1.0).excursion_m, A, 1e-4 * A) << phase;
    pts[200].y() += 4 * A;  // one point far out: the range follows it, the fit barely moves
    const scincus::WaveShape s = scincus::measure_wave_shape(pts, 1.0);
    EXPECT_GT(s.excursion_m, 1.4 * A) << phase;
    EXPECT_NEAR(s.amplitude_m, A, 0.05 * A) << phase;
  }
}

TEST(WaveShape, StraightChainHasNoAmplitude) {
  std::vector<double> angles(6, 0.0);
  scincus::WaveShape s = scincus::measure_wave_shape(scincus::chain_centerline(angles, 0.1), 1.0);
  EXPECT_NEAR(s.wavelength_m, 0.7, 1e-12);
  EXPECT_NEAR(s.amplitude_m, 0.0, 1e-12);
}

class Calibration : public ::testing::TestWithParam<int> {};

TEST_P(Calibration, PrescribedShapeHitsTargetWithinOnePercent) {
  const int n = GetParam();
  for (double target : {0.1, 0.2, 0.3}) {
    double beta0 = calibrate_amplitude_rad(target, n, 1.0);
    EXPECT_GT(beta0, 0.0);
    double got = prescribed_A_over_lambda(beta0, n, 1.0);
    EXPECT_NEAR(got, target, 0.01 * target) << "N = " << n;
    // And the shape at each single phase is close too (not only the average).
    std::vector<double> angles;
    for (double phase : {0.0, 1.0, 2.5}) {
      scincus::wave_angles_rad(beta0, 1.0, n, phase, angles);
      double single = scincus::measure_wave_shape(scincus::chain_centerline(angles, 1.0 / n), 1.0).A_over_lambda();
      EXPECT_NEAR(single, target, 0.12 * target) << "N = " << n << " phase " << phase;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Segments, Calibration, ::testing::Values(5, 7, 15, 48));

// The definition of A/lambda (docs/model.md §4) written out again here, with
// nothing from the library: joint angles beta0 sin(2 pi i / N - phase), the
// chain drawn segment by segment, the axis from its first point to its last,
// lambda its extent, A the amplitude of the least-squares sine of that
// wavelength plus offset and tilt (normal equations), averaged over phases;
// or, with `excursion`, A as half the lateral range across that axis.
double independent_A_over_lambda(double beta0, int n, bool excursion = false) {
  constexpr int kPhases = 24, kSamples = 16;
  double sum = 0;
  for (int k = 0; k < kPhases; ++k) {
    const double phase = 2 * M_PI * k / kPhases;
    std::vector<double> px{0.0}, py{0.0};
    double heading = 0, x = 0, y = 0;
    for (int seg = 0; seg < n; ++seg) {
      if (seg > 0) heading += beta0 * std::sin(2 * M_PI * seg / n - phase);
      for (int j = 1; j <= kSamples; ++j) {
        px.push_back(x - std::cos(heading) * j / (kSamples * double(n)));
        py.push_back(y - std::sin(heading) * j / (kSamples * double(n)));
      }
      x = px.back(), y = py.back();
    }
    const double ex = px.back() - px.front(), ey = py.back() - py.front(), lambda = std::hypot(ex, ey);
    if (excursion) {
      double v_min = 0, v_max = 0;
      for (size_t i = 0; i < px.size(); ++i) {
        const double v = (-(px[i] - px[0]) * ey + (py[i] - py[0]) * ex) / lambda;
        v_min = std::min(v_min, v), v_max = std::max(v_max, v);
      }
      sum += 0.5 * (v_max - v_min) / lambda;
      continue;
    }
    double m[4][5] = {};
    for (size_t i = 0; i < px.size(); ++i) {
      const double u = ((px[i] - px[0]) * ex + (py[i] - py[0]) * ey) / lambda;
      const double v = (-(px[i] - px[0]) * ey + (py[i] - py[0]) * ex) / lambda;
      const double row[4] = {std::sin(2 * M_PI * u / lambda), std::cos(2 * M_PI * u / lambda), 1.0, u};
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) m[r][c] += row[r] * row[c];
        m[r][4] += row[r] * v;
      }
    }
    for (int c = 0; c < 4; ++c) {  // Gauss-Jordan with partial pivoting
      int piv = c;
      for (int r = c + 1; r < 4; ++r)
        if (std::fabs(m[r][c]) > std::fabs(m[piv][c])) piv = r;
      for (int j = 0; j < 5; ++j) std::swap(m[c][j], m[piv][j]);
      for (int r = 0; r < 4; ++r) {
        if (r == c) continue;
        const double f = m[r][c] / m[c][c];
        for (int j = 0; j < 5; ++j) m[r][j] -= f * m[c][j];
      }
    }
    sum += std::hypot(m[0][4] / m[0][0], m[1][4] / m[1][1]) / lambda;
  }
  return sum / kPhases;
}

TEST(Calibration, CalibratedAmplitudeGivesTheTargetByAnIndependentMeasure) {
  for (int n : {5, 7, 15, 48}) {
    for (double target : {0.1, 0.2, 0.3}) {
      const double beta0 = calibrate_amplitude_rad(target, n, 1.0);
      EXPECT_NEAR(independent_A_over_lambda(beta0, n), target, 0.01 * target) << "N = " << n;
    }
  }
}

// The other definition of A (docs/results.md, sensitivity table): half the
// body's largest lateral range. A wave of joint angles (a serpenoid in the
// smooth limit) is not a sine across the axis: its crests are flatter, so at
// large amplitude it needs a few percent more beta0 for the same excursion
// than for the same fitted sine (N = 7, A/lambda 0.2: 0.916 against 0.899 rad).
TEST(Calibration, ExcursionCalibrationGivesTheTargetExcursion) {
  for (int n : {5, 7, 15, 48}) {
    for (double target : {0.1, 0.2, 0.3}) {
      const double beta0 = calibrate_amplitude_rad(target, n, 1.0, scincus::AmplitudeMeasure::Excursion);
      EXPECT_NEAR(independent_A_over_lambda(beta0, n, true), target, 0.01 * target) << "N = " << n;
    }
  }
  for (double target : {0.2, 0.3}) {
    const double by_excursion = calibrate_amplitude_rad(target, 48, 1.0, scincus::AmplitudeMeasure::Excursion);
    EXPECT_GT(by_excursion, 1.03 * calibrate_amplitude_rad(target, 48, 1.0)) << target;
  }
}

TEST(Calibration, UnreachableTargetIsRefused) {
  EXPECT_THROW(calibrate_amplitude_rad(5.0, 7, 1.0), std::domain_error);
}

TEST(Calibration, LargerTargetNeedsLargerAmplitude) {
  EXPECT_LT(calibrate_amplitude_rad(0.1, 7, 1.0), calibrate_amplitude_rad(0.2, 7, 1.0));
}

}  // namespace
