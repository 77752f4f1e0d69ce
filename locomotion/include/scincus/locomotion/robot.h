#pragma once
// What a robot plugin built and what a gait prescribes, as World services for
// the gaits, contacts and sensors that need them (header only: no link
// needed to publish or read them).
#include <scincus/world.h>

#include <string>
#include <vector>

namespace scincus {

/// What the robot plugin built. Segments run from the head (index 0) to the
/// tail; joints[i] links segments[i] and segments[i+1].
struct RobotInfo {
  static constexpr const char* kServiceName = "scincus.locomotion.RobotInfo/1";
  std::vector<BodyHandle> segments;
  std::vector<JointHandle> joints;
  double length_m = 0.0;  // overall body length
  double width_m = 0.0;
  double height_m = 0.0;
  double mass_kg = 0.0;
  double segment_length_m = 0.0;  // length / N: joint to joint
};

/// What the gait prescribes, for sensors and the swim summary.
struct GaitInfo {
  static constexpr const char* kServiceName = "scincus.locomotion.GaitInfo/2";
  bool present = false;
  double frequency_hz = 0.0;
  double wavelengths_on_body = 1.0;  // xi
  double amplitude_rad = 0.0;        // beta0
  double A_over_lambda = 0.0;        // the calibration target (0 if beta0 was given)
  bool A_is_excursion = false;       // the target's A: half the lateral range (else the fitted sine)
  double ramp_cycles = 1.0;          // cycles over which the amplitude ramps in
  double start_s = 0.0;              // the gait starts (ramps in from rest) at this time
};

/// A robot plugin's setup publishes what it built; its joints become the
/// ones the gait drives.
inline void publish_robot(World& world, RobotInfo info, const std::string& owner) {
  world.set_actuated_joints(info.joints);
  world.publish_service(std::move(info), owner);
}
inline void publish_gait(World& world, GaitInfo info, const std::string& owner) {
  info.present = true;
  world.publish_service(std::move(info), owner);
}

/// The scene's robot, or an empty one (no segments) when it has none.
inline const RobotInfo& robot_info(const World& world) {
  static const RobotInfo none;
  const RobotInfo* robot = world.find_service<RobotInfo>();
  return robot ? *robot : none;
}
/// The scene's gait, or one with `present` false.
inline const GaitInfo& gait_info(const World& world) {
  static const GaitInfo none;
  const GaitInfo* gait = world.find_service<GaitInfo>();
  return gait ? *gait : none;
}

}  // namespace scincus
