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
  /// resumed run calls setup() first, then load_state().
  virtual void save_state(StateWriter& out) const { (void)out; }
  virtual void load_state(StateReader& in) { (void)in; }
  /// A plugin is checkpointable only when it says so: override this to
  /// return true once save_state/load_state hold all of its state (or it
  /// has none beyond its parameters and the World). Otherwise a run asked
  /// for checkpoints is refused before it starts, naming the plugin, rather
  /// than resuming silently wrong.
  virtual bool supports_checkpoint() const { return false; }
  /// The key of this instance in the scene ("dem", "com_tracker", ...).
  std::string instance_name;
};

/// Creates the bodies and joints of what the experiment drives: a robot, an
/// intruder, a rod. Robots that a gait drives call World::set_actuated_joints
/// (locomotion robots publish_robot, scincus/locomotion/robot.h, which does it).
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

/// Records. Called after every step with the World at the step's end time
/// (the first call sees t = dt); samples at its own rate. The t = 0 sample
/// convention: a sensor whose series starts at t = 0 writes that row in
/// setup() (the World holds the initial state then), so every series begins
/// at t = 0 (a resumed run cuts every series back to its checkpoint, so the
/// row is not written twice).
class SCINCUS_API SensorPlugin : public PluginBase {
 public:
  virtual void sample(World& world) = 0;
};

}  // namespace scincus
