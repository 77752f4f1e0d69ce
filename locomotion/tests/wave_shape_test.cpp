// The travelling wave's shape and its calibration: the prescribed shape has
// the target A/lambda.
#include <gtest/gtest.h>
#include <scincus/locomotion/swim.h>
#include <scincus/locomotion/wave_shape.h>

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

TEST(Calibration, UnreachableTargetIsRefused) {
  EXPECT_THROW(calibrate_amplitude_rad(5.0, 7, 1.0), std::domain_error);
}

TEST(Calibration, LargerTargetNeedsLargerAmplitude) {
  EXPECT_LT(calibrate_amplitude_rad(0.1, 7, 1.0), calibrate_amplitude_rad(0.2, 7, 1.0));
}

}  // namespace
