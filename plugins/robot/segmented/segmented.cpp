#include "segmented.h"

#include <cmath>

namespace scincus::robot {

std::vector<ParamDecl> segmented_param_decls() {
  return {
      int_param("segments", 7, "number of segments N (the study: 7; 5 to 48 at fixed body size)").range(2, 48),
      real_param("length_m", 0.48, "m", "overall body length (joint-to-joint segments of length/N)").above(0),
      real_param("width_m", 0.028, "m", "body width (diameter of the half discs at the joints)").above(0),
      real_param("height_m", 0.054, "m", "body height (vertical prism)").above(0),
      real_param("mass_kg", 0.83, "kg", "total mass, spread evenly over the segments").above(0),
      choice_param("motion", "free_heave", {"fixed_depth", "free_heave", "free"},
                   "degrees of freedom per segment (docs/model.md §3)"),
      vec3_param("center_m", Vec3(0, 0, 0.027), "m", "centre of the straight body at the start"),
      real_param("yaw_deg", 0.0, "deg", "initial heading of the head (0: +x)").range(-360, 360),
      real_param("max_torque_N_m", 50.0, "N m", "motor torque limit per joint").above(0),
      choice_param("end_shape", "round", {"round", "flat"},
                   "round: half discs of the body's width at the joints (docs/model.md §3); flat: plain boxes "
                   "joint to joint, whose outline opens at a bent joint"),
  };
}

SegmentedParams segmented_params_from(const ParamSet& p) {
  SegmentedParams s;
  s.segments = static_cast<int>(p.integer("segments"));
  s.length_m = p.real("length_m");
  s.width_m = p.real("width_m");
  s.height_m = p.real("height_m");
  s.mass_kg = p.real("mass_kg");
  const std::string& motion = p.choice("motion");
  s.motion = motion == "fixed_depth" ? MotionMode::FixedDepth
             : motion == "free"      ? MotionMode::Free
                                     : MotionMode::FreeHeave;
  s.center_m = p.vec3("center_m");
  s.yaw_rad = p.real("yaw_deg") * kPi / 180.0;
  s.max_torque_N_m = p.real("max_torque_N_m");
  s.flat_ends = p.choice("end_shape") == "flat";
  return s;
}

void SegmentedRobot::setup(World& world) {
  const SegmentedParams& p = params_;
  const int n = p.segments;
  const double seg_len = p.length_m / n;
  RobotInfo info;
  info.length_m = p.length_m;
  info.width_m = p.width_m;
  info.height_m = p.height_m;
  info.mass_kg = p.mass_kg;
  info.segment_length_m = seg_len;
  const Quat heading(Eigen::AngleAxisd(p.yaw_rad, Vec3::UnitZ()));
  const Vec3 forward = heading * Vec3::UnitX();
  for (int i = 0; i < n; ++i) {
    BodyDesc d;
    d.name = "segment_" + std::to_string(i);
    if (p.flat_ends) {
      d.shape.kind = ShapeKind::Box;
      d.shape.half_extents_m = Vec3(0.5 * seg_len, 0.5 * p.width_m, 0.5 * p.height_m);
    } else {
      d.shape.kind = ShapeKind::SegmentPrism;
      d.shape.length_m = seg_len;
      d.shape.width_m = p.width_m;
      d.shape.height_m = p.height_m;
    }
    d.mass_kg = p.mass_kg / n;
    d.pose.position_m = p.center_m + forward * (0.5 * p.length_m - (i + 0.5) * seg_len);
    d.pose.orientation = heading;
    d.motion = p.motion;
    d.group = 1;
    info.segments.push_back(world.create_body(d));
  }
  for (int i = 0; i + 1 < n; ++i) {
    RevoluteJointDesc j;
    j.parent = info.segments[i];
    j.child = info.segments[i + 1];
    j.pivot_in_parent_m = Vec3(-0.5 * seg_len, 0, 0);
    j.pivot_in_child_m = Vec3(0.5 * seg_len, 0, 0);
    j.axis_local = Vec3::UnitZ();
    j.max_torque_N_m = p.max_torque_N_m;
    info.joints.push_back(world.create_revolute_joint(j));
  }
  publish_robot(world, info, instance_name);
}

}  // namespace scincus::robot
