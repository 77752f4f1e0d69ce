#pragma once
// The World: the clock, the bodies and joints, and what plugins share.
// Everything a plugin may do to the simulation goes through this class.
#include "scincus/export.h"
#include <memory>
#include <string>
#include <vector>

#include "scincus/body.h"
#include "scincus/log.h"
#include "scincus/math.h"
#include "scincus/series.h"
#include "scincus/state.h"
#include "scincus/summary.h"

namespace scincus {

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

  /// The joints the gait drives, head to tail: the robot plugin sets them in
  /// its setup; GaitPlugin::joint_angles_rad gets one angle per joint.
  void set_actuated_joints(const std::vector<JointHandle>& joints);
  const std::vector<JointHandle>& actuated_joints() const;

  /// Typed objects a plugin offers others for the run: the DEM bed's
  /// particles, the robot's geometry, the gait's shape. A service type names
  /// itself and its layout version,
  ///   struct BedView { static constexpr const char* kServiceName = "scincus.dem.BedView/2"; ... };
  /// so a plugin built against another layout finds nothing instead of
  /// misreading it. The owner keeps the object alive for the run; one owner
  /// per type (a second offer of the same type is an error naming both).
  template <class T>
  void offer_service(T* object, const std::string& owner) {
    offer_service_named(T::kServiceName, object, owner);
  }
  /// Offers a copy of `value` that the World keeps for the run (plain value
  /// services: the robot's geometry, the gait's shape); returns it.
  template <class T>
  T& publish_service(T value, const std::string& owner) {
    auto held = std::make_shared<T>(std::move(value));
    T* object = held.get();
    offer_service_named(T::kServiceName, object, owner, std::move(held));
    return *object;
  }
  /// The service of type T, or nullptr when no plugin offers one.
  template <class T>
  T* find_service() const { return static_cast<T*>(find_service_named(T::kServiceName)); }
  /// Whether any plugin has looked the service up (find_service), offered
  /// or not: a provider whose service costs work each step (a bed gathered
  /// from other processes) keeps it current only when someone reads it.
  template <class T>
  bool service_sought() const { return service_sought_named(T::kServiceName); }

  /// A line for the user through the logger (scincus/log.h): "SOURCE: TEXT"
  /// (warnings "SOURCE: warning: TEXT"); Info is silent under --quiet or a
  /// quiet run (RunOptions::quiet), warnings never are.
  using LogLevel = scincus::LogLevel;
  void log(LogLevel level, const std::string& source, const std::string& text) const;
  bool quiet() const;
  void set_quiet(bool quiet);
  /// True once a stop was asked (a signal): a plugin that works for long
  /// outside the step loop (a bed preparation in setup) polls it about every
  /// tenth of a second and throws RunInterrupted.
  bool stop_requested() const;

  // Outputs.
  const std::string& scene_name() const;
  void set_scene_name(const std::string& name);
  Summary& summary();
  const std::string& output_dir() const;  // empty: no files written
  /// output_dir()/relative_path with its parent folders created; empty when
  /// the run writes no files. Throws InputError when a folder cannot be made.
  std::string output_path(const std::string& relative_path) const;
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
  void offer_service_named(const char* type_name, void* object, const std::string& owner,
                           std::shared_ptr<void> held = nullptr);
  void* find_service_named(const char* type_name) const;
  bool service_sought_named(const char* type_name) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scincus
