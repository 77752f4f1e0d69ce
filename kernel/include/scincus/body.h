#pragma once
// Bodies and joints as plain descriptions and small handles. Plugins never
// see the multibody backend: they describe bodies, then push on them and read
// them through World.
#include "scincus/export.h"
#include <cstdint>
#include <string>

#include "scincus/math.h"

namespace scincus {

struct SCINCUS_API BodyHandle {
  std::int32_t index = -1;
  bool valid() const { return index >= 0; }
  bool operator==(const BodyHandle& o) const { return index == o.index; }
  bool operator!=(const BodyHandle& o) const { return index != o.index; }
};

struct SCINCUS_API JointHandle {
  std::int32_t index = -1;
  bool valid() const { return index >= 0; }
};

enum class ShapeKind {
  Sphere,
  Box,
  // The robot segment of docs/model.md §3: a vertical prism whose plan is a
  // rectangle `length_m` x `width_m` (along body x, y) closed by a half disc of
  // diameter `width_m` at each end, `height_m` tall (body z).
  SegmentPrism,
};

/// A body's shape in its own frame (origin at the centre of mass).
struct SCINCUS_API Shape {
  ShapeKind kind = ShapeKind::Sphere;
  double radius_m = 0.01;                  // Sphere
  Vec3 half_extents_m = Vec3(0.01, 0.01, 0.01);  // Box
  double length_m = 0.0;  // SegmentPrism: straight part (centre to centre of the end discs)
  double width_m = 0.0;   // SegmentPrism
  double height_m = 0.0;  // SegmentPrism
};

/// Which degrees of freedom a body has. The study's motion modes:
/// fixed_depth (x, y, yaw), free_heave (x, y, z, yaw), free (all six).
enum class MotionMode { FixedDepth, FreeHeave, Free };

struct SCINCUS_API BodyDesc {
  std::string name;
  Shape shape;
  double mass_kg = 1.0;
  Vec3 inertia_kg_m2 = Vec3::Zero();  // principal moments; zero: computed from the shape
  Pose pose;
  Vec3 linear_velocity_m_s = Vec3::Zero();
  Vec3 angular_velocity_rad_s = Vec3::Zero();
  MotionMode motion = MotionMode::Free;
  bool kinematic = false;        // moved by set_body_velocity only, feels no force
  double friction = 1.0;  // multiplies a rigid floor's coefficient (Bullet combines by product)
  bool collides_with_rigid = true;  // takes part in rigid (Bullet) contacts
  int group = 0;                 // bodies of one group (one robot) share a number
};

struct SCINCUS_API RevoluteJointDesc {
  BodyHandle parent;           // nearer the head
  BodyHandle child;
  Vec3 pivot_in_parent_m = Vec3::Zero();
  Vec3 pivot_in_child_m = Vec3::Zero();
  Vec3 axis_local = Vec3::UnitZ();  // same axis in both bodies' frames
  double max_torque_N_m = 50.0;     // motor torque limit
};

/// A static, infinite rigid plane (a floor): n . x = offset.
struct SCINCUS_API RigidPlaneDesc {
  Vec3 normal = Vec3::UnitZ();
  double offset_m = 0.0;
  double friction = 0.5;
  // Per-axis friction factor applied in each robot body's own frame
  // (x along the body axis): (1,1,1) is isotropic.
  Vec3 anisotropic_friction = Vec3::Ones();
};

}  // namespace scincus
