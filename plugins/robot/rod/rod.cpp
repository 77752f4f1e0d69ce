// A kinematic rod the size of one robot segment (docs/model.md §7): a SegmentPrism
// dragged at constant speed through the medium at a fixed depth, its axis at
// the angle psi to the velocity. The drag relations of RFT are measured with
// it (sensor/drag_force).
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

#include <cmath>

namespace scincus::robot {

class Rod : public RobotPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit Rod(const ParamSet& p) : p_(p) {}

  void setup(World& world) override {
    const double psi = p_.real("psi_deg") * kPi / 180.0;
    const double dir = p_.real("direction_deg") * kPi / 180.0;
    const double speed = p_.real("speed_m_s");
    BodyDesc d;
    d.name = "rod";
    d.shape.kind = ShapeKind::SegmentPrism;
    d.shape.length_m = p_.real("length_m");
    d.shape.width_m = p_.real("width_m");
    d.shape.height_m = p_.real("height_m");
    d.mass_kg = p_.real("mass_kg");
    d.pose.position_m = p_.vec3("center_m");
    // The axis (body x) is at +psi (counter-clockwise) from the velocity.
    d.pose.orientation = Quat(Eigen::AngleAxisd(dir + psi, Vec3::UnitZ()));
    d.linear_velocity_m_s = speed * Vec3(std::cos(dir), std::sin(dir), 0.0);
    d.angular_velocity_rad_s = Vec3::Zero();
    d.motion = MotionMode::FixedDepth;
    d.kinematic = true;  // moved at the set velocity; the medium's forces are recorded, not felt
    d.collides_with_rigid = false;
    d.group = 1;
    rod_ = world.create_body(d);
    RobotInfo info;
    info.segments.push_back(rod_);
    info.length_m = d.shape.length_m;
    info.width_m = d.shape.width_m;
    info.height_m = d.shape.height_m;
    info.mass_kg = d.mass_kg;
    info.segment_length_m = d.shape.length_m;
    publish_robot(world, info, instance_name);
    velocity_ = d.linear_velocity_m_s;
  }

  void finish(World& world) override {
    Summary& s = world.summary();
    s.set("rod_psi_deg", p_.real("psi_deg"));
    s.set("rod_speed_m_s", p_.real("speed_m_s"));
    s.set("rod_depth_center_z_m", p_.vec3("center_m").z());
    // Kinematic: the velocity must not have changed.
    s.set("rod_velocity_error_m_s", (world.body_linear_velocity(rod_) - velocity_).norm());
  }

 private:
  ParamSet p_;
  BodyHandle rod_;
  Vec3 velocity_ = Vec3::Zero();
};

}  // namespace scincus::robot

SCINCUS_PLUGIN_LIBRARY(rod) {
  using namespace scincus;
  PluginInfo info{
      kind::kRobot, "rod", "1.0",
      "kinematic rod (one robot segment: segment prism) dragged at constant speed, axis at psi to the velocity",
      {
          real_param("psi_deg", 90.0, "deg", "angle between the rod's axis and its velocity (0: along the axis)")
              .range(-180, 180),
          real_param("speed_m_s", 0.05, "m/s", "drag speed").above(0).range(0, 100),
          real_param("direction_deg", 0.0, "deg", "direction of the velocity in the horizontal plane (0: +x)")
              .range(-360, 360),
          vec3_param("center_m", Vec3(0, 0, 0), "m", "centre of the rod at the start"),
          real_param("length_m", 0.48 / 7, "m", "straight part, centre to centre of the end discs (a segment: L/N)")
              .above(0),
          real_param("width_m", 0.028, "m", "width, and diameter of the end half discs").above(0),
          real_param("height_m", 0.054, "m", "height of the vertical prism").above(0),
          real_param("mass_kg", 0.83 / 7, "kg", "mass (the rod is kinematic: it only sets the time-step check)")
              .above(0),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<robot::Rod>(p); }};
  info.outputs = {
      summary_key("rod_psi_deg", "deg", "angle between the rod's axis and its velocity (psi_deg)"),
      summary_key("rod_speed_m_s", "m/s", "drag speed (speed_m_s)"),
      summary_key("rod_depth_center_z_m", "m", "height of the rod's centre: the depth of the drag"),
      summary_key("rod_velocity_error_m_s", "m/s",
                  "change of the rod's velocity over the run (must be 0: kinematic)"),
  };
  registry.add(std::move(info));
}
