// The travelling wave's shape: joint angles, the A/lambda they give, and the
// amplitude that gives a target A/lambda.
#include "scincus/locomotion/wave_shape.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "scincus/locomotion/swim.h"

namespace scincus {

void wave_angles_rad(double amplitude_rad, double wavelengths, int segments, double phase_rad,
                     std::vector<double>& angles_rad) {
  angles_rad.resize(segments - 1);
  for (int i = 1; i < segments; ++i)
    angles_rad[i - 1] = amplitude_rad * wavelengths * std::sin(2 * kPi * wavelengths * i / segments - phase_rad);
}

double prescribed_A_over_lambda(double amplitude_rad, int segments, double wavelengths,
                                AmplitudeMeasure measure) {
  // Averaged over phases across one cycle: the chain's shape changes a little
  // as the wave runs along a finite number of joints.
  constexpr int kPhases = 24;
  std::vector<double> angles;
  double sum = 0.0;
  for (int k = 0; k < kPhases; ++k) {
    wave_angles_rad(amplitude_rad, wavelengths, segments, 2 * kPi * k / kPhases, angles);
    sum += measure_wave_shape(chain_centerline(angles, 1.0 / segments), wavelengths).A_over_lambda(measure);
  }
  return sum / kPhases;
}

double calibrate_amplitude_rad(double target, int segments, double wavelengths, AmplitudeMeasure measure) {
  if (!(target > 0)) return 0.0;
  // A/lambda grows with beta0 from 0 until the chain folds; bisect below the fold.
  double lo = 0.0, hi = 0.05, f_hi = prescribed_A_over_lambda(hi, segments, wavelengths, measure);
  double best_hi = hi, best_f = f_hi;
  while (f_hi < target && hi < 3.0) {
    lo = hi;
    hi *= 1.25;
    f_hi = prescribed_A_over_lambda(hi, segments, wavelengths, measure);
    if (f_hi < best_f) break;  // past the fold: the target is out of reach
    best_hi = hi;
    best_f = f_hi;
  }
  if (f_hi < target)
    throw std::domain_error("A/lambda = " + std::to_string(target) + " cannot be reached with " +
                            std::to_string(segments) + " segments and " + std::to_string(wavelengths) +
                            " wavelength(s) on the body (at most about " + std::to_string(best_f) + ")");
  (void)best_hi;
  for (int it = 0; it < 60; ++it) {
    double mid = 0.5 * (lo + hi);
    if (prescribed_A_over_lambda(mid, segments, wavelengths, measure) < target) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace scincus
