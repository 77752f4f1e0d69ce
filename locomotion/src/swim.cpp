#include "scincus/locomotion/swim.h"

#include "scincus/locomotion/wave_shape.h"

#include <Eigen/Dense>
#include <algorithm>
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
  double v_min = 0.0, v_max = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector2d rel = points[i] - points.front();
    double u = rel.dot(axis);
    design(i, 0) = std::sin(k * u);
    design(i, 1) = std::cos(k * u);
    design(i, 2) = 1.0;
    design(i, 3) = u;
    v[i] = rel.dot(normal);
    v_min = std::min(v_min, v[i]);
    v_max = std::max(v_max, v[i]);
  }
  shape.excursion_m = 0.5 * (v_max - v_min);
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
  const RobotInfo& robot = robot_info(world);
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
  const RobotInfo& robot = robot_info(world);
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

void HarmonicFit::add(double phase_rad, double value) {
  if (n == 0) shift = value;
  const double v = value - shift, si = std::sin(phase_rad), co = std::cos(phase_rad);
  ++n;
  s += si;
  c += co;
  ss += si * si;
  cc += co * co;
  sc += si * co;
  y += v;
  ys += v * si;
  yc += v * co;
  yy += v * v;
}

HarmonicFit::Result HarmonicFit::solve() const {
  Result r;
  r.samples = n;
  if (n < 3) return r;
  Eigen::Matrix3d m;
  m << static_cast<double>(n), s, c, s, ss, sc, c, sc, cc;
  const Eigen::Vector3d rhs(y, ys, yc);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sv = svd.singularValues();
  if (!(sv[2] > 1e-10 * sv[0])) return r;  // all samples at (nearly) one phase
  const Eigen::Vector3d coef = svd.solve(rhs);
  r.mean = coef[0] + shift;
  r.amplitude = std::hypot(coef[1], coef[2]);
  // Residual sum of squares of a least-squares fit: sum y^2 - coef . (X^T y).
  const double rss = std::max(0.0, yy - coef.dot(rhs));
  r.residual_rms = std::sqrt(rss / static_cast<double>(n));
  return r;
}

MeanAndError mean_and_standard_error(const std::vector<double>& values) {
  MeanAndError r;
  const size_t n = values.size();
  if (n == 0) return r;
  double sum = 0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(n);
  if (n < 2) return r;
  double sq = 0;
  for (double v : values) sq += (v - r.mean) * (v - r.mean);
  r.se = std::sqrt(sq / static_cast<double>(n - 1) / static_cast<double>(n));
  return r;
}

double shape_min_along(const Shape& shape, const Pose& pose, const Vec3& direction) {
  const Vec3 d = direction.normalized();
  const Eigen::Matrix3d rot = pose.orientation.toRotationMatrix();
  const Vec3 ex = rot.col(0), ey = rot.col(1), ez = rot.col(2);
  const double centre = pose.position_m.dot(d);
  switch (shape.kind) {
    case ShapeKind::Sphere:
      return centre - shape.radius_m;
    case ShapeKind::Box:
      return centre - shape.half_extents_m.x() * std::fabs(ex.dot(d)) -
             shape.half_extents_m.y() * std::fabs(ey.dot(d)) - shape.half_extents_m.z() * std::fabs(ez.dot(d));
    case ShapeKind::SegmentPrism: {
      // Four circles of radius w/2 in planes normal to the body's z, at
      // +-length/2 along its x and +-height/2 along its z; a circle's lowest
      // point along d lies r * |d projected on its plane| below its centre.
      const double dz = ez.dot(d);
      return centre - 0.5 * shape.length_m * std::fabs(ex.dot(d)) - 0.5 * shape.height_m * std::fabs(dz) -
             0.5 * shape.width_m * std::sqrt(std::max(0.0, 1.0 - dz * dz));
    }
  }
  return centre;
}

double WallClearance::min_m() const { return gap_m[closest()]; }

int WallClearance::closest() const {
  int best = 0;
  for (int k = 1; k < kWalls; ++k)
    if (gap_m[k] < gap_m[best]) best = k;
  return best;
}

const char* WallClearance::name(int wall) {
  static const char* names[kWalls] = {"x_min", "x_max", "y_min", "y_max", "floor"};
  return wall >= 0 && wall < kWalls ? names[wall] : "?";
}

WallClearance wall_clearance(const ContainerWalls& walls, const Shape& shape, const Pose& pose) {
  WallClearance w;
  if (walls.side_x) {
    w.gap_m[WallClearance::kXMin] = shape_min_along(shape, pose, Vec3::UnitX()) - walls.lo_m[0];
    w.gap_m[WallClearance::kXMax] = walls.hi_m[0] + shape_min_along(shape, pose, -Vec3::UnitX());
  }
  if (walls.side_y) {
    w.gap_m[WallClearance::kYMin] = shape_min_along(shape, pose, Vec3::UnitY()) - walls.lo_m[1];
    w.gap_m[WallClearance::kYMax] = walls.hi_m[1] + shape_min_along(shape, pose, -Vec3::UnitY());
  }
  if (walls.floor) w.gap_m[WallClearance::kFloor] = shape_min_along(shape, pose, Vec3::UnitZ()) - walls.lo_m[2];
  return w;
}

SwimEnvelope predict_swim_envelope(const GaitInfo& gait, int segments, double segment_length_m, double width_m) {
  SwimEnvelope e;
  const double xi = gait.wavelengths_on_body > 0 ? gait.wavelengths_on_body : 1.0;
  const double r = 0.5 * width_m;
  if (segments < 1 || !(segment_length_m > 0)) return e;
  if (segments < 2 || !(gait.amplitude_rad > 0)) {
    e.wavelength_m = segments * segment_length_m / xi;
    e.lateral_m = r;
    e.ahead_m = e.behind_m = 0.5 * segments * segment_length_m + r;
    return e;
  }
  constexpr int kPhases = 48, kSamples = 16;
  std::vector<double> angles(segments - 1);
  double sum_lambda = 0;
  for (int k = 0; k < kPhases; ++k) {
    const double phase = 2 * kPi * k / kPhases;
    wave_angles_rad(gait.amplitude_rad, xi, segments, phase, angles);
    const std::vector<Eigen::Vector2d> line = chain_centerline(angles, segment_length_m, kSamples);
    sum_lambda += measure_wave_shape(line, xi).wavelength_m;
    // Joints (segment ends) are every kSamples points; equal segment masses.
    Eigen::Vector2d com(0, 0), heading(0, 0);
    for (int seg = 0; seg < segments; ++seg) {
      const Eigen::Vector2d front = line[seg * kSamples], back = line[(seg + 1) * kSamples];
      com += 0.5 * (front + back) / segments;
      heading += (front - back).normalized();
    }
    heading.normalize();
    const Eigen::Vector2d across(-heading.y(), heading.x());
    for (int j = 0; j <= segments; ++j) {
      const Eigen::Vector2d rel = line[j * kSamples] - com;
      e.lateral_m = std::max(e.lateral_m, std::fabs(rel.dot(across)) + r);
      e.ahead_m = std::max(e.ahead_m, rel.dot(heading) + r);
      e.behind_m = std::max(e.behind_m, -rel.dot(heading) + r);
    }
  }
  e.wavelength_m = sum_lambda / kPhases;
  return e;
}

}  // namespace scincus
