#pragma once
// Shape and cycle measures shared by gaits and swimming sensors (docs/model.md §4-5).
#include <cmath>
#include <vector>

#include "scincus/body.h"
#include "scincus/math.h"
#include "scincus/locomotion/robot.h"
#include "scincus/world.h"

namespace scincus {

/// Amplitude and wavelength of a planar body wave. The body axis is the line
/// from the first point to the last; lambda is the extent along it divided by
/// the number of wavelengths on the body; A is the amplitude of the
/// least-squares sinusoid of that wavelength (plus offset and tilt) fitted
/// across the axis; the excursion is half the body's lateral range across
/// the axis (the two agree for a pure sine of whole wavelengths).
enum class AmplitudeMeasure { SineFit, Excursion };
struct WaveShape {
  double amplitude_m = 0.0;   // least-squares sine
  double excursion_m = 0.0;   // (max - min) / 2 of the lateral offset from the axis
  double wavelength_m = 0.0;
  double A_over_lambda() const { return wavelength_m > 0 ? amplitude_m / wavelength_m : 0.0; }
  double A_over_lambda(AmplitudeMeasure m) const {
    if (!(wavelength_m > 0)) return 0.0;
    return (m == AmplitudeMeasure::Excursion ? excursion_m : amplitude_m) / wavelength_m;
  }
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

/// Whole cycles after the gait's start and its start-up cycles (docs/model.md §5):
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

/// Least-squares fit of y = a + b sin(phase) + c cos(phase), accumulated one
/// sample at a time (a plain struct of sums: it is checkpointed by copy).
/// The fit is exact (to round-off) for any signal of that form, whatever the
/// sampling, so a pure sine sampled every step gives its amplitude; a few
/// one-sample spikes among n samples move it by about (spike height) * 2/n.
/// Values are taken relative to the first one, which keeps the sums of
/// squares free of cancellation when the signal has a large mean.
struct HarmonicFit {
  long long n = 0;
  double shift = 0;  // the first value; the sums hold value - shift
  double s = 0, c = 0, ss = 0, cc = 0, sc = 0, y = 0, ys = 0, yc = 0, yy = 0;

  void add(double phase_rad, double value);
  struct Result {
    long long samples = 0;
    double mean = NAN;          // a
    double amplitude = NAN;     // hypot(b, c): the Fourier component at the fitted frequency
    double residual_rms = NAN;  // RMS of y - fit: what the mean and the fundamental leave
  };
  /// NaN fields with fewer than 3 samples or a degenerate design (all
  /// samples at one phase).
  Result solve() const;
};

/// Mean of per-cycle values and its standard error (sample standard
/// deviation / sqrt(n)); se is NaN for fewer than 2 values, both for none.
struct MeanAndError {
  double mean = NAN;
  double se = NAN;
};
MeanAndError mean_and_standard_error(const std::vector<double>& values);

/// The walls of a rectangular container (the DEM bed's, a World service:
/// World::find_service<ContainerWalls>()): floor at lo_m[2], side walls at lo_m/hi_m in x and y. A wall
/// that is off does not count. The open top never counts.
struct ContainerWalls {
  static constexpr const char* kServiceName = "scincus.locomotion.ContainerWalls/1";
  double lo_m[3] = {0, 0, 0};
  double hi_m[3] = {0, 0, 0};
  bool floor = true;
  bool side_x = true;
  bool side_y = true;
  double mean_diameter_m = NAN;  // of the bed's particles, to express clearances in bead diameters
};

/// Smallest value of p . direction over the points p of a body (its exact
/// shape at `pose`): the support function in -direction. A segment prism is
/// the convex hull of its four end circles (top and bottom of each end disc),
/// so this is exact for it in any orientation, as for spheres and boxes.
double shape_min_along(const Shape& shape, const Pose& pose, const Vec3& direction);

/// Gap between a body and each container wall (m; +inf for a wall that is off;
/// negative: the body reaches through it).
struct WallClearance {
  enum Wall { kXMin, kXMax, kYMin, kYMax, kFloor, kWalls };
  double gap_m[kWalls] = {INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
  double min_m() const;
  int closest() const;  // index of the wall with the smallest gap
  static const char* name(int wall);  // "x_min" ... "floor"
};
WallClearance wall_clearance(const ContainerWalls& walls, const Shape& shape, const Pose& pose);

/// What a traveling wave (docs/model.md §4, amplitude gait.amplitude_rad) makes of
/// a chain of equal segments, over one cycle at full amplitude, in the frame
/// of the body's mean heading (x along the mean direction of the segments,
/// origin at the centre of mass): the wavelength along x, how far the outline
/// (segment discs of diameter width_m included) reaches across and ahead.
/// A gait whose amplitude is not known (0) gives the straight body:
/// wavelength = body length / wavelengths on body, no lateral excursion.
struct SwimEnvelope {
  double wavelength_m = 0;
  double lateral_m = 0;   // largest |y| of the outline
  double ahead_m = 0;     // largest x of the outline (the nose)
  double behind_m = 0;    // largest -x (the tail)
};
SwimEnvelope predict_swim_envelope(const GaitInfo& gait, int segments, double segment_length_m, double width_m);

}  // namespace scincus
