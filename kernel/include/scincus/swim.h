#pragma once
// Shape and cycle measures shared by gaits and swimming sensors (model.md §4-5).
#include <vector>

#include "scincus/math.h"
#include "scincus/world.h"

namespace scincus {

/// Amplitude and wavelength of a planar body wave. The body axis is the line
/// from the first point to the last; lambda is the extent along it divided by
/// the number of wavelengths on the body; A is the amplitude of the
/// least-squares sinusoid of that wavelength (plus offset and tilt) fitted
/// across the axis.
struct WaveShape {
  double amplitude_m = 0.0;
  double wavelength_m = 0.0;
  double A_over_lambda() const { return wavelength_m > 0 ? amplitude_m / wavelength_m : 0.0; }
};
WaveShape measure_wave_shape(const std::vector<Eigen::Vector2d>& centerline_m, double wavelengths_on_body);

/// Centreline (plan view, densely sampled) of a chain of equal segments of
/// `segment_length_m` whose joints have `angles_rad` (child relative to parent,
/// counter-clockwise positive), the head pointing to +x.
std::vector<Eigen::Vector2d> chain_centerline(const std::vector<double>& angles_rad, double segment_length_m,
                                              int samples_per_segment = 16);

/// The robot's current centreline from its segment poses (head to tail).
std::vector<Eigen::Vector2d> robot_centerline(const World& world, int samples_per_segment = 16);

/// Mass-weighted centre of mass of the robot's segments.
Vec3 robot_center_of_mass(const World& world);

/// Whole cycles after the gait's start and its start-up cycles (model.md §5):
/// [start_s, end_s].
struct CycleWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  int cycles = 0;
  bool contains(double t_s) const { return t_s >= start_s - 1e-12 && t_s <= end_s + 1e-12; }
};
/// `duration_s` is what the run covers; a run of whole steps of `step_s` that
/// ends within half a step of a cycle's end has covered that cycle (a
/// duration of whole cycles is rounded to whole steps).
CycleWindow measurement_window(const GaitInfo& gait, double duration_s, double step_s = 0.0);

}  // namespace scincus
