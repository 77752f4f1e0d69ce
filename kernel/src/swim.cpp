#include "scincus/swim.h"

#include <Eigen/Dense>
#include <cmath>

namespace scincus {

WaveShape measure_wave_shape(const std::vector<Eigen::Vector2d>& points, double wavelengths_on_body) {
  WaveShape shape;
  if (points.size() < 4 || !(wavelengths_on_body > 0)) return shape;
  Eigen::Vector2d axis = points.back() - points.front();
  double extent = axis.norm();
  if (extent <= 0) return shape;
  axis /= extent;
  Eigen::Vector2d normal(-axis.y(), axis.x());
  shape.wavelength_m = extent / wavelengths_on_body;
  const double k = 2 * kPi / shape.wavelength_m;
  // v(u) = a sin(k u) + b cos(k u) + c + d u, least squares.
  Eigen::MatrixXd design(points.size(), 4);
  Eigen::VectorXd v(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector2d rel = points[i] - points.front();
    double u = rel.dot(axis);
    design(i, 0) = std::sin(k * u);
    design(i, 1) = std::cos(k * u);
    design(i, 2) = 1.0;
    design(i, 3) = u;
    v[i] = rel.dot(normal);
  }
  Eigen::Vector4d coef = design.colPivHouseholderQr().solve(v);
  shape.amplitude_m = std::hypot(coef[0], coef[1]);
  return shape;
}

std::vector<Eigen::Vector2d> chain_centerline(const std::vector<double>& angles_rad, double segment_length_m,
                                              int samples_per_segment) {
  std::vector<Eigen::Vector2d> pts;
  Eigen::Vector2d p(0, 0);
  double heading = 0.0;  // direction the head points to
  pts.push_back(p);
  for (size_t seg = 0; seg <= angles_rad.size(); ++seg) {
    if (seg > 0) heading += angles_rad[seg - 1];
    Eigen::Vector2d step = -segment_length_m * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    for (int s = 1; s <= samples_per_segment; ++s) pts.push_back(p + step * (double(s) / samples_per_segment));
    p += step;
  }
  return pts;
}

std::vector<Eigen::Vector2d> robot_centerline(const World& world, int samples_per_segment) {
  const RobotInfo& robot = world.robot();
  std::vector<Eigen::Vector2d> pts;
  const double half = 0.5 * robot.segment_length_m;
  for (size_t i = 0; i < robot.segments.size(); ++i) {
    Pose pose = world.body_pose(robot.segments[i]);
    Vec3 front = pose.to_world(Vec3(half, 0, 0));
    Vec3 back = pose.to_world(Vec3(-half, 0, 0));
    if (i == 0) pts.emplace_back(front.x(), front.y());
    for (int s = 1; s <= samples_per_segment; ++s) {
      Vec3 q = front + (back - front) * (double(s) / samples_per_segment);
      pts.emplace_back(q.x(), q.y());
    }
  }
  return pts;
}

Vec3 robot_center_of_mass(const World& world) {
  const RobotInfo& robot = world.robot();
  Vec3 sum = Vec3::Zero();
  double mass = 0.0;
  for (BodyHandle b : robot.segments) {
    double m = world.body_desc(b).mass_kg;
    sum += m * world.body_pose(b).position_m;
    mass += m;
  }
  return mass > 0 ? Vec3(sum / mass) : Vec3::Zero();
}

CycleWindow measurement_window(const GaitInfo& gait, double duration_s, double step_s) {
  CycleWindow w;
  if (!gait.present || !(gait.frequency_hz > 0)) return w;
  const double period = 1.0 / gait.frequency_hz;
  // The start-up cycles are those the amplitude ramps over (at least one).
  const double startup_cycles = std::max(1.0, std::ceil(gait.ramp_cycles - 1e-9));
  w.start_s = gait.start_s + startup_cycles * period;
  w.cycles = static_cast<int>(std::floor((duration_s + 0.5 * step_s - w.start_s) / period + 1e-9));
  if (w.cycles < 0) w.cycles = 0;
  w.end_s = w.start_s + w.cycles * period;
  return w;
}

}  // namespace scincus
