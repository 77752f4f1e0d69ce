#pragma once
// Vector types of the SDK. Eigen is part of the public interface: plugins get
// the same fixed-size value types the kernel uses, with no conversions.
#include "scincus/export.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace scincus {
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// Position and orientation of a body's centre of mass in the world frame.
struct SCINCUS_API Pose {
  Vec3 position_m = Vec3::Zero();
  Quat orientation = Quat::Identity();

  Vec3 to_world(const Vec3& local_m) const { return position_m + orientation * local_m; }
  Vec3 to_local(const Vec3& world_m) const { return orientation.conjugate() * (world_m - position_m); }
};

constexpr double kPi = 3.14159265358979323846;
}  // namespace scincus
