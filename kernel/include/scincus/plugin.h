#pragma once
// The plugin kinds and what each does in a step. Calls cross the plugin
// boundary once per plugin per step, never per particle or per contact.
//
// Order within World::step (time t -> t + dt):
//   1. gait:     joint targets for t + dt           (GaitPlugin::joint_angles_rad)
//   2. contacts: forces and torques on bodies at t  (ContactPlugin::apply_forces)
//   3. the multibody step (Bullet) integrates bodies and joints
//   4. sensors:  sample at t + dt when due           (SensorPlugin::sample)
#include "scincus/export.h"
#include <string>
#include <vector>

#include "scincus/param.h"
#include "scincus/state.h"

namespace scincus {

class World;

/// Every plugin instance; created by its factory from validated parameters.
class SCINCUS_API PluginBase {
 public:
  virtual ~PluginBase() = default;
  /// Called once after every plugin of the scene exists, in the order
  /// robot, gait, contacts, sensors. Bodies are created here.
  virtual void setup(World& world) { (void)world; }
  /// Called once after the last step (also after a failed run), to add
  /// results to the summary and flush outputs.
  virtual void finish(World& world) { (void)world; }
  /// Checkpoints (`--checkpoint-every`, `--resume`): everything beyond its
  /// parameters and the World's bodies that the plugin needs to continue
  /// bit-identically (accumulators, sample clocks, a bed's particles). A
  /// resumed run calls setup() first, then load_state(). Plugins whose
  /// behaviour depends only on parameters and the World keep the defaults.
  virtual void save_state(StateWriter& out) const { (void)out; }
  virtual void load_state(StateReader& in) { (void)in; }
  /// False for a plugin whose state cannot be saved yet: a run asked for
  /// checkpoints is then refused before it starts, naming the plugin.
  virtual bool supports_checkpoint() const { return true; }
  /// The key of this instance in the scene ("dem", "com_tracker", ...).
  std::string instance_name;
};

/// Creates the bodies and joints of what the experiment drives: a robot, an
/// intruder, a rod. Publishes them with World::set_robot.
class SCINCUS_API RobotPlugin : public PluginBase {};

/// Prescribes joint angles.
class SCINCUS_API GaitPlugin : public PluginBase {
 public:
  /// Target angle of each joint (index 0 nearest the head) at time t_s.
  virtual void joint_angles_rad(double t_s, std::vector<double>& angles_rad) = 0;
};

/// Pushes on bodies: granular beds, floors, resistive media.
class SCINCUS_API ContactPlugin : public PluginBase {
 public:
  /// Before the run: the largest time step the plugin's contact law allows
  /// for this scene (infinity when it sets no limit). World::dt_s above it
  /// is refused as bad input.
  virtual double max_stable_dt_s(const World& world) const {
    (void)world;
    return 1e300;
  }
  /// Add this step's forces to bodies with World::add_force / add_torque.
  virtual void apply_forces(World& world) = 0;
  /// Work units done per step for the throughput figure (particles for a
  /// DEM bed); 0 for none.
  virtual long long particle_count() const { return 0; }
};

/// Records. Called every step; samples at its own rate.
class SCINCUS_API SensorPlugin : public PluginBase {
 public:
  virtual void sample(World& world) = 0;
};

}  // namespace scincus
