#pragma once
// The travelling wave of docs/model.md §4 as a shape, for gaits, predictions
// and measures alike:
//   beta(i) = beta0 * xi * sin(2 pi xi i / N - phase),  i = 1..N-1
#include <vector>

#include "scincus/locomotion/swim.h"

namespace scincus {

/// beta0 such that the chain's prescribed shape has the target A/lambda,
/// averaged over one cycle (the study calibrated by filming the robot on a
/// rigid surface), A measured as `measure` says. Throws std::domain_error if
/// the target cannot be reached.
double calibrate_amplitude_rad(double A_over_lambda, int segments, double wavelengths,
                               AmplitudeMeasure measure = AmplitudeMeasure::SineFit);

/// A/lambda of the prescribed shape for amplitude beta0, averaged over a cycle.
double prescribed_A_over_lambda(double amplitude_rad, int segments, double wavelengths,
                                AmplitudeMeasure measure = AmplitudeMeasure::SineFit);

/// The joint angles (unramped) at phase 2 pi f t.
void wave_angles_rad(double amplitude_rad, double wavelengths, int segments, double phase_rad,
                     std::vector<double>& angles_rad);

}  // namespace scincus
