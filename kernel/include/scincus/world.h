#pragma once
// The World: the clock, the bodies and joints, and what plugins share.
// Everything a plugin may do to the simulation goes through this class.
#include "scincus/export.h"
#include <memory>
#include <string>
#include <vector>

#include "scincus/body.h"
#include "scincus/math.h"
#include "scincus/series.h"
#include "scincus/state.h"
#include "scincus/summary.h"

namespace scincus {

/// What the robot plugin built, for gaits and sensors. Segments run from the
/// head (index 0) to the tail; joints[i] links segments[i] and segments[i+1].
struct SCINCUS_API RobotInfo {
  std::vector<BodyHandle> segments;
  std::vector<JointHandle> joints;
  double length_m = 0.0;  // overall body length
  double width_m = 0.0;
  double height_m = 0.0;
  double mass_kg = 0.0;
  double segment_length_m = 0.0;  // length / N: joint to joint
};

/// What the gait prescribes, for sensors and the swim summary.
struct SCINCUS_API GaitInfo {
  bool present = false;
  double frequency_hz = 0.0;
  double wavelengths_on_body = 1.0;  // xi
  double amplitude_rad = 0.0;        // beta0
  double A_over_lambda = 0.0;        // the calibration target (0 if beta0 was given)
  double ramp_cycles = 1.0;          // cycles over which the amplitude ramps in
  double start_s = 0.0;              // the gait starts (ramps in from rest) at this time
};

struct SCINCUS_API WorldSettings {
  double dt_s = 1e-3;
  double duration_s = 1.0;
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.81);
  int solver_iterations = 100;
  // A body whose centre leaves this box stops the run (exit 3).
  Vec3 domain_min_m = Vec3(-100, -100, -100);
  Vec3 domain_max_m = Vec3(100, 100, 100);
};

class SCINCUS_API World {
 public:
  explicit World(const WorldSettings& settings, std::string output_dir = "");
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Clock.
  double time_s() const;
  double dt_s() const;
  long long step_index() const;
  const WorldSettings& settings() const;
  Vec3 gravity_m_s2() const;

  // Bodies.
  BodyHandle create_body(const BodyDesc& desc);
  int body_count() const;
  BodyHandle body(int index) const { return BodyHandle{index}; }
  BodyHandle find_body(const std::string& name) const;  // invalid if none
  const BodyDesc& body_desc(BodyHandle body) const;
  Pose body_pose(BodyHandle body) const;
  Vec3 body_linear_velocity(BodyHandle body) const;    // m/s, of the centre of mass
  Vec3 body_angular_velocity(BodyHandle body) const;   // rad/s, world frame
  Vec3 body_velocity_at(BodyHandle body, const Vec3& point_m) const;
  void set_body_pose(BodyHandle body, const Pose& pose);
  void set_body_velocity(BodyHandle body, const Vec3& linear_m_s, const Vec3& angular_rad_s);
  void set_body_kinematic(BodyHandle body, bool kinematic);
  /// Changes a body's degrees of freedom (the robot is held while a bed relaxes).
  void set_body_motion(BodyHandle body, MotionMode motion);

  // Forces for this step; cleared after each step.
  void add_force(BodyHandle body, const Vec3& force_N, const Vec3& point_m);
  void add_central_force(BodyHandle body, const Vec3& force_N);
  void add_torque(BodyHandle body, const Vec3& torque_N_m);
  /// What contact plugins applied this step so far (force, and torque about
  /// the centre of mass). Sensors read the previous step's values.
  Vec3 body_applied_force(BodyHandle body) const;
  Vec3 body_applied_torque(BodyHandle body) const;
  /// Whether every force and torque added so far this step is finite.
  bool pending_forces_finite() const;

  // Joints.
  JointHandle create_revolute_joint(const RevoluteJointDesc& desc);
  int joint_count() const;
  double joint_angle_rad(JointHandle joint) const;
  double joint_velocity_rad_s(JointHandle joint) const;
  void set_joint_target(JointHandle joint, double angle_rad);
  double joint_target_rad(JointHandle joint) const;
  /// Torque the joint's motor applied in the last step, about the joint axis.
  double joint_torque_N_m(JointHandle joint) const;

  const RevoluteJointDesc& joint_desc(JointHandle joint) const;

  // Rigid floors.
  void add_rigid_plane(const RigidPlaneDesc& desc);
  int rigid_plane_count() const;
  const RigidPlaneDesc& rigid_plane(int index) const;

  // What plugins share.
  void set_robot(const RobotInfo& robot);
  const RobotInfo& robot() const;
  void set_gait(const GaitInfo& gait);
  const GaitInfo& gait() const;
  /// Named objects a plugin offers others (the DEM bed's particles for the
  /// camera, for instance). The owner keeps the object alive for the run.
  void set_service(const std::string& name, void* object);
  void* service(const std::string& name) const;
  template <class T>
  T* service_as(const std::string& name) const { return static_cast<T*>(service(name)); }

  // Outputs.
  const std::string& scene_name() const;
  void set_scene_name(const std::string& name);
  Summary& summary();
  const std::string& output_dir() const;  // empty: no files written
  /// Opens series/<name>.csv; with no output directory the series discards rows.
  Series open_series(const std::string& name, const std::vector<std::string>& columns);
  int threads() const;
  void set_threads(int threads);

  /// Advances one step without plugins (the kernel's loop calls the plugins;
  /// tests may drive a bare world with this).
  void step_bodies();
  /// Checks every body for NaN and for leaving the domain; throws SimulationError.
  void check_bodies() const;

  // Checkpoints (the run loop uses these): the clock, every body's and
  // joint's state, and how much of each series file was written.
  void save_state(StateWriter& out) const;
  /// After setup in a resumed run: restores the state and cuts every series
  /// back to its length at the checkpoint.
  void load_state(StateReader& in);
  /// In a resumed run, open_series continues the existing files.
  void set_resuming(bool resuming);
  /// True while a resumed run sets up: plugins skip their start-of-run
  /// outputs (load_state follows and restores where they were).
  bool resuming() const;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace scincus
