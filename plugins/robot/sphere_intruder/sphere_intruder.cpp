// A free sphere intruder for the impact test (docs/model.md §2): the study's
// aluminium ball (6.35 cm, 385 g) above a granular bed, either released from
// rest at `release_height_m` (gap between its lowest point and the surface)
// or launched so that it reaches the surface at `impact_speed_m_s`, starting
// `gap_m` above it. The bed surface height is a parameter (the robot is set up
// before the contact plugins).
#include <cmath>
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

namespace scincus::robot {

class SphereIntruder : public RobotPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit SphereIntruder(const ParamSet& p) : p_(p) {}

  void setup(World& world) override {
    const double d = p_.real("diameter_m"), surface = p_.real("surface_z_m");
    const double g = -world.gravity_m_s2().z();
    const double v_imp = p_.real("impact_speed_m_s");
    double h, v0;
    if (v_imp > 0) {
      h = p_.real("gap_m");
      const double v2 = v_imp * v_imp - 2 * g * h;
      if (v2 < 0)
        throw p_.error("impact_speed_m_s", "too slow to start gap_m above the surface; use release_height_m");
      v0 = -std::sqrt(v2);
    } else {
      h = p_.real("release_height_m");
      v0 = 0;
    }
    const Vec3 xy = p_.vec3("position_m");
    BodyDesc b;
    b.name = "intruder";
    b.shape.kind = ShapeKind::Sphere;
    b.shape.radius_m = 0.5 * d;
    b.mass_kg = p_.real("mass_kg");
    b.pose.position_m = Vec3(xy.x(), xy.y(), surface + h + 0.5 * d);
    b.linear_velocity_m_s = Vec3(0, 0, v0);
    b.motion = MotionMode::Free;
    b.collides_with_rigid = false;
    RobotInfo info;
    info.segments.push_back(world.create_body(b));
    info.length_m = info.width_m = info.height_m = d;
    info.mass_kg = b.mass_kg;
    publish_robot(world, info, instance_name);
    Summary& s = world.summary();
    s.set("intruder_start_speed_m_s", -v0);
    s.set("intruder_impact_speed_m_s", std::sqrt(v0 * v0 + 2 * g * h));
  }

 private:
  ParamSet p_;
};

}  // namespace scincus::robot

SCINCUS_PLUGIN_LIBRARY(sphere_intruder) {
  using namespace scincus;
  PluginInfo info{
      kind::kRobot, "sphere_intruder", "1.0", "free sphere dropped or launched onto a bed (impact test)",
      {
          real_param("diameter_m", 0.0635, "m", "sphere diameter").above(0),
          real_param("mass_kg", 0.385, "kg", "sphere mass").above(0),
          vec3_param("position_m", Vec3::Zero(), "m", "horizontal position (x, y; z is ignored)"),
          real_param("surface_z_m", 0.0, "m", "height of the bed surface under the sphere"),
          real_param("impact_speed_m_s", 0.0, "m/s",
                     "speed on reaching the surface (0: release from rest at release_height_m)").at_least(0),
          real_param("release_height_m", 0.05, "m", "drop height of the lowest point above the surface, from rest")
              .at_least(0),
          real_param("gap_m", 0.002, "m", "with impact_speed_m_s: start this far above the surface").at_least(0),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<robot::SphereIntruder>(p); }};
  info.outputs = {
      summary_key("intruder_start_speed_m_s", "m/s", "downward speed at the start (0: released from rest)"),
      summary_key("intruder_impact_speed_m_s", "m/s", "free-fall speed on reaching the bed surface"),
  };
  registry.add(std::move(info));
}
