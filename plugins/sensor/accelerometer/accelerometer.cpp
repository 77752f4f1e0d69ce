// Accelerometer on a body (the impact intruder of docs/model.md §2).
//
// What it measures, like the study's accelerometer in the ball: the specific
// force, i.e. the force the contact plugins applied to the body in the step
// (World::body_applied_force, the DEM's force averaged over its sub-steps)
// divided by the body's mass, in units of g = 9.81 m/s^2. In free fall it
// reads 0; resting on the bed it reads 1 (upward). The series also holds the
// kinematic acceleration from velocity differences between samples (which
// includes gravity), for comparison.
//
// Summary: peak_acceleration_g (largest |specific force| / g),
// peak_acceleration_time_s, penetration_depth_m: the deepest the body's lowest
// point went below the levelled bed surface (the World service dem::BedView, surface_z; NaN
// when there is no prepared bed).
#include <cmath>
#include <limits>
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

#include "scincus/dem/types.h"

namespace scincus::sensors {

namespace {
constexpr double kG = 9.81;

// Lowest point of a body below its centre (world z), from its shape and pose.
double lowest_offset(const BodyDesc& d, const Pose& pose) {
  const Eigen::Matrix3d R = pose.orientation.toRotationMatrix();
  switch (d.shape.kind) {
    case ShapeKind::Sphere: return d.shape.radius_m;
    case ShapeKind::Box: {
      const Vec3 h = d.shape.half_extents_m;
      return std::fabs(R(2, 0)) * h.x() + std::fabs(R(2, 1)) * h.y() + std::fabs(R(2, 2)) * h.z();
    }
    case ShapeKind::SegmentPrism: {
      const double r = 0.5 * d.shape.width_m;
      return std::fabs(R(2, 0)) * 0.5 * d.shape.length_m + std::fabs(R(2, 2)) * 0.5 * d.shape.height_m +
             r * std::sqrt(std::max(0.0, 1 - R(2, 2) * R(2, 2)));
    }
  }
  return 0;
}
}  // namespace

class Accelerometer : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit Accelerometer(const ParamSet& p) : clock_(p.real("rate_hz")), body_name_(p.string("body")) {}

  void setup(World& world) override {
    if (body_name_.empty()) {
      if (!robot_info(world).segments.empty()) body_ = robot_info(world).segments[0];
      else if (world.body_count() > 0) body_ = world.body(0);
    } else {
      body_ = world.find_body(body_name_);
    }
    if (!body_.valid())
      throw InputError(body_name_.empty() ? "accelerometer: the scene has no body"
                                          : "accelerometer: no body named '" + body_name_ + "'");
    mass_ = world.body_desc(body_).mass_kg;
    bed_ = world.find_service<dem::BedView>();
    series_ = world.open_series(instance_name, {"t_s", "z_m", "vz_m_s", "ax_g", "ay_g", "az_g", "a_g",
                                                "az_kinematic_g", "depth_m"});
    prev_v_ = world.body_linear_velocity(body_);
    prev_t_ = world.time_s();
  }

  void sample(World& world) override {
    const Vec3 F = world.body_applied_force(body_);
    const Vec3 a = F / (mass_ * kG);
    const double mag = a.norm();
    const double t = world.time_s();
    if (mag > peak_) { peak_ = mag; peak_t_ = t; }
    const Pose pose = world.body_pose(body_);
    const double bottom = pose.position_m.z() - lowest_offset(world.body_desc(body_), pose);
    double depth = NAN;
    if (bed_ && std::isfinite(bed_->surface_z)) {
      depth = bed_->surface_z - bottom;
      max_depth_ = std::max(max_depth_, depth);
    }
    const Vec3 v = world.body_linear_velocity(body_);
    if (!clock_.due(t)) return;
    const double akin = t > prev_t_ ? (v.z() - prev_v_.z()) / (t - prev_t_) / kG : 0.0;
    prev_v_ = v;
    prev_t_ = t;
    series_.append({t, pose.position_m.z(), v.z(), a.x(), a.y(), a.z(), mag, akin, depth});
  }

  void save_state(StateWriter& out) const override {
    clock_.save_state(out);
    for (int k = 0; k < 3; ++k) out.value(prev_v_[k]);
    out.value(prev_t_);
    out.value(peak_);
    out.value(peak_t_);
    out.value(max_depth_);
  }
  void load_state(StateReader& in) override {
    clock_.load_state(in);
    for (int k = 0; k < 3; ++k) in.value(prev_v_[k]);
    in.value(prev_t_);
    in.value(peak_);
    in.value(peak_t_);
    in.value(max_depth_);
  }

  void finish(World& world) override {
    Summary& s = world.summary();
    s.set("peak_acceleration_g", peak_);
    s.set("peak_acceleration_time_s", peak_t_);
    s.set("penetration_depth_m", bed_ && std::isfinite(bed_->surface_z) ? max_depth_
                                                                         : std::numeric_limits<double>::quiet_NaN());
  }

 private:
  SampleClock clock_;
  std::string body_name_;
  BodyHandle body_;
  double mass_ = 1;
  const dem::BedView* bed_ = nullptr;
  Series series_;
  Vec3 prev_v_ = Vec3::Zero();
  double prev_t_ = 0, peak_ = 0, peak_t_ = NAN, max_depth_ = -std::numeric_limits<double>::infinity();
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(accelerometer) {
  using namespace scincus;
  PluginInfo info{
      kind::kSensor, "accelerometer", "1.0",
      "a body's specific force (contact force / m) in g, peak value and penetration below the bed surface",
      {
          real_param("rate_hz", 0.0, "Hz", "sampling rate of the series (0: every step); the peak uses every step")
              .range(0, 1e9),
          string_param("body", "", "body name (empty: the robot's first segment, else the first body)"),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<sensors::Accelerometer>(p); }};
  info.outputs = {
      series_column("t_s", "s", "simulated time"),
      series_column("z_m", "m", "body's centre height"),
      series_column("vz_m_s", "m/s", "body's vertical velocity"),
      series_column("ax_g", "1", "specific force x (contact force / mass), in g = 9.81 m s^-2"),
      series_column("ay_g", "1", "specific force y, in g"),
      series_column("az_g", "1", "specific force z, in g (0 in free fall, 1 at rest on the bed)"),
      series_column("a_g", "1", "magnitude of the specific force, in g"),
      series_column("az_kinematic_g", "1", "vertical acceleration from velocity differences (includes gravity), in g"),
      series_column("depth_m", "m",
                    "depth of the body's lowest point below the bed surface (NaN without a poured bed)"),
      summary_key("peak_acceleration_g", "1", "largest |specific force| / g, every step"),
      summary_key("peak_acceleration_time_s", "s", "when the peak happened"),
      summary_key("penetration_depth_m", "m",
                  "deepest the body's lowest point went below the levelled bed surface (null: no poured bed)"),
  };
  registry.add(std::move(info));
}
