#pragma once
// Captures a World (bodies, robot, gait, the DEM bed , World service dem::BedView)
// into the snapshot structures of snapshot_format.h. Shared by the
// `snapshots` sensor (which writes them) and the `camera` sensor (which
// renders them), so a live frame and a replayed one are drawn from the same data.
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

#include <cmath>

#include "scincus/dem/types.h"
#include "sensor/snapshots/snapshot_format.h"

namespace scincus::snapshots {

/// The DEM bed, if the scene has one (null otherwise).
inline const dem::BedView* find_bed(const World& world) { return world.find_service<dem::BedView>(); }

/// `extra_planes` are added to the world's rigid planes.
inline Header capture_header(const World& world, const std::vector<Plane>& extra_planes = {}) {
  Header h;
  h.scene = world.scene_name().empty() ? std::string("scene") : world.scene_name();
  const RobotInfo& robot = robot_info(world);
  std::vector<bool> is_robot(world.body_count(), false);
  for (BodyHandle b : robot.segments) {
    if (b.index >= 0 && b.index < world.body_count()) is_robot[b.index] = true;
    h.robot_segments.push_back(b.index);
  }
  for (int i = 0; i < world.body_count(); ++i) {
    const BodyDesc& d = world.body_desc(world.body(i));
    BodyInfo b;
    b.name = d.name;
    b.shape = static_cast<std::uint8_t>(d.shape.kind);
    b.robot = is_robot[i] ? 1 : 0;
    b.radius = d.shape.radius_m;
    for (int k = 0; k < 3; ++k) b.half[k] = d.shape.half_extents_m[k];
    b.length = d.shape.length_m;
    b.width = d.shape.width_m;
    b.height = d.shape.height_m;
    b.mass = d.mass_kg;
    h.bodies.push_back(b);
  }
  h.robot_length = robot.length_m;
  h.robot_width = robot.width_m;
  h.robot_height = robot.height_m;
  h.segment_length = robot.segment_length_m;
  const GaitInfo& g = gait_info(world);
  h.has_gait = g.present ? 1 : 0;
  h.gait_frequency_hz = g.frequency_hz;
  h.gait_wavelengths = g.wavelengths_on_body;
  h.gait_amplitude_rad = g.amplitude_rad;
  if (const dem::BedView* bed = find_bed(world)) {
    h.has_container = 1;
    for (int k = 0; k < 3; ++k) {
      h.lo[k] = bed->container.lo[k];
      h.hi[k] = bed->container.hi[k];
    }
    h.floor = bed->container.floor;
    h.side_x = bed->container.side_x;
    h.side_y = bed->container.side_y;
    h.lid = bed->container.lid;
    h.surface_z = bed->surface_z;
    h.density = bed->density;
  }
  for (int i = 0; i < world.rigid_plane_count(); ++i) {
    const RigidPlaneDesc& d = world.rigid_plane(i);
    Plane p;
    for (int k = 0; k < 3; ++k) p.normal[k] = d.normal[k];
    p.offset = d.offset_m;
    h.planes.push_back(p);
  }
  h.planes.insert(h.planes.end(), extra_planes.begin(), extra_planes.end());
  h.joints = static_cast<std::uint32_t>(world.joint_count());
  return h;
}

/// The state now. Particles go in id order when their ids are 0..n-1 (the
/// engine reorders them in memory); otherwise they keep the engine's order
/// and the frame carries the ids.
inline void capture_frame(const World& world, Frame& f, bool with_particles = true) {
  f.t = world.time_s();
  const int nb = world.body_count();
  f.body_pose.resize(static_cast<std::size_t>(nb) * 7);
  for (int i = 0; i < nb; ++i) {
    const Pose p = world.body_pose(world.body(i));
    double* o = &f.body_pose[static_cast<std::size_t>(i) * 7];
    o[0] = p.position_m.x(); o[1] = p.position_m.y(); o[2] = p.position_m.z();
    o[3] = p.orientation.w(); o[4] = p.orientation.x(); o[5] = p.orientation.y(); o[6] = p.orientation.z();
  }
  f.joint_angle.resize(world.joint_count());
  for (int j = 0; j < world.joint_count(); ++j)
    f.joint_angle[j] = static_cast<float>(world.joint_angle_rad(JointHandle{j}));
  const dem::BedView* bed = with_particles ? find_bed(world) : nullptr;
  const int n = bed ? bed->count : 0;
  f.x.resize(n); f.y.resize(n); f.z.resize(n); f.r.resize(n); f.speed.resize(n);
  f.id.clear();
  if (n == 0) return;
  bool permutation = bed->id != nullptr;
  if (permutation) {
    std::vector<char> seen(n, 0);
    for (int i = 0; i < n && permutation; ++i) {
      const std::int32_t k = bed->id[i];
      if (k < 0 || k >= n || seen[k]) permutation = false;
      else seen[k] = 1;
    }
  }
  for (int i = 0; i < n; ++i) {
    const int k = permutation ? bed->id[i] : i;
    f.x[k] = static_cast<float>(bed->x_at(i));
    f.y[k] = static_cast<float>(bed->y_at(i));
    f.z[k] = static_cast<float>(bed->z_at(i));
    f.r[k] = static_cast<float>(bed->radius_at(i));
    f.speed[k] = static_cast<float>(std::sqrt(bed->vx_at(i) * bed->vx_at(i) + bed->vy_at(i) * bed->vy_at(i) + bed->vz_at(i) * bed->vz_at(i)));
  }
  if (!permutation && bed->id) f.id.assign(bed->id, bed->id + n);
}

}  // namespace scincus::snapshots
