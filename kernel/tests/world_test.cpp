// The World over its backend: free fall against the analytic solution, joint
// angle convention, motion modes, applied forces.
#include <gtest/gtest.h>
#include <scincus/scincus.h>

namespace {

scincus::WorldSettings settings(double dt_s) {
  scincus::WorldSettings s;
  s.dt_s = dt_s;
  s.duration_s = 1.0;
  return s;
}

scincus::BodyDesc sphere(const char* name, double mass_kg, scincus::Vec3 at) {
  scincus::BodyDesc d;
  d.name = name;
  d.shape.kind = scincus::ShapeKind::Sphere;
  d.shape.radius_m = 0.01;
  d.mass_kg = mass_kg;
  d.pose.position_m = at;
  return d;
}

TEST(World, FreeFallMatchesSymplecticEulerExactly) {
  scincus::World world(settings(1e-3));
  auto b = world.create_body(sphere("ball", 0.1, scincus::Vec3(0, 0, 1)));
  for (int i = 0; i < 500; ++i) world.step_bodies();
  // Semi-implicit Euler: v_n = -g n dt, z_n = z0 - g dt^2 n (n + 1) / 2.
  const double n = 500, dt = 1e-3, g = 9.81;
  EXPECT_NEAR(world.body_linear_velocity(b).z(), -g * n * dt, 1e-12);
  EXPECT_NEAR(world.body_pose(b).position_m.z(), 1.0 - g * dt * dt * n * (n + 1) / 2, 1e-9);
  EXPECT_NEAR(world.time_s(), 0.5, 1e-15);
}

TEST(World, AppliedForceAndTorqueAreRecordedAndAct) {
  scincus::WorldSettings s = settings(1e-3);
  s.gravity_m_s2.setZero();
  scincus::World world(s);
  auto b = world.create_body(sphere("ball", 2.0, scincus::Vec3::Zero()));
  world.add_force(b, scincus::Vec3(4, 0, 0), scincus::Vec3(0, 0.5, 0));
  EXPECT_TRUE(world.pending_forces_finite());
  world.step_bodies();
  EXPECT_NEAR(world.body_linear_velocity(b).x(), 4.0 / 2.0 * 1e-3, 1e-12);
  EXPECT_NEAR(world.body_applied_force(b).x(), 4.0, 1e-12);
  EXPECT_NEAR(world.body_applied_torque(b).z(), -2.0, 1e-12);  // r x F = (0, .5, 0) x (4, 0, 0)
  world.add_central_force(b, scincus::Vec3(NAN, 0, 0));
  EXPECT_FALSE(world.pending_forces_finite());
}

TEST(World, JointAngleIsChildYawRelativeToParentCounterClockwise) {
  scincus::WorldSettings s = settings(1e-3);
  s.gravity_m_s2.setZero();
  scincus::World world(s);
  scincus::BodyDesc a = sphere("a", 0.1, scincus::Vec3(0.05, 0, 0));
  scincus::BodyDesc b = sphere("b", 0.1, scincus::Vec3(-0.05, 0, 0));
  a.motion = b.motion = scincus::MotionMode::FixedDepth;
  auto ha = world.create_body(a);
  auto hb = world.create_body(b);
  scincus::RevoluteJointDesc j;
  j.parent = ha;
  j.child = hb;
  j.pivot_in_parent_m = scincus::Vec3(-0.05, 0, 0);
  j.pivot_in_child_m = scincus::Vec3(0.05, 0, 0);
  auto joint = world.create_revolute_joint(j);
  world.set_joint_target(joint, 0.5);
  for (int i = 0; i < 2000; ++i) world.step_bodies();
  auto yaw = [&](scincus::BodyHandle h) {
    scincus::Vec3 x = world.body_pose(h).orientation * scincus::Vec3::UnitX();
    return std::atan2(x.y(), x.x());
  };
  EXPECT_NEAR(world.joint_angle_rad(joint), 0.5, 1e-3);
  EXPECT_NEAR(yaw(hb) - yaw(ha), 0.5, 1e-3);
  // fixed_depth holds z, roll and pitch.
  EXPECT_NEAR(world.body_pose(hb).position_m.z(), 0.0, 1e-12);
}

TEST(World, KinematicBodyMovesAtItsSetVelocityWhateverTheForce) {
  scincus::World world(settings(1e-3));
  auto b = world.create_body(sphere("rod", 1.0, scincus::Vec3::Zero()));
  world.set_body_kinematic(b, true);
  world.set_body_velocity(b, scincus::Vec3(0.1, 0, 0), scincus::Vec3::Zero());
  for (int i = 0; i < 100; ++i) {
    world.add_central_force(b, scincus::Vec3(0, 50, 0));
    world.step_bodies();
  }
  EXPECT_NEAR(world.body_pose(b).position_m.x(), 0.01, 1e-12);
  EXPECT_NEAR(world.body_pose(b).position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(world.body_pose(b).position_m.z(), 0.0, 1e-12);
}

}  // namespace

namespace {
struct CostlyService {
  static constexpr const char* kServiceName = "test.CostlyService/1";
  int value = 0;
};
struct OtherService {
  static constexpr const char* kServiceName = "test.OtherService/1";
};
}  // namespace

// A provider keeps a costly service current only once someone looked it up
// (the lammps_bed view): a lookup is recorded whether or not it is offered.
TEST(World, ServiceSoughtRecordsLookupsOfferedOrNot) {
  scincus::World world(settings(1e-3));
  CostlyService s;
  world.offer_service(&s, "provider");
  EXPECT_FALSE(world.service_sought<CostlyService>());
  EXPECT_FALSE(world.service_sought<OtherService>());
  EXPECT_EQ(world.find_service<OtherService>(), nullptr);
  EXPECT_TRUE(world.service_sought<OtherService>());
  EXPECT_FALSE(world.service_sought<CostlyService>());
  EXPECT_EQ(world.find_service<CostlyService>(), &s);
  EXPECT_TRUE(world.service_sought<CostlyService>());
}
