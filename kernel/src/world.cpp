// World over the Bullet backend (double precision). Nothing of Bullet leaves
// this file: plugins see handles, poses and forces.
#include "scincus/world.h"

#include "scincus/files.h"
#include "scincus/log.h"

#include <btBulletDynamicsCommon.h>
#include <omp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>

#include "scincus/error.h"
#include "scincus/scene.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "Scincus needs Bullet's double-precision build (pkg-config bullet-float64)"
#endif

namespace scincus {

namespace {
btVector3 to_bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 to_vec(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
btQuaternion to_bt(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
Quat to_quat(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
btTransform to_bt(const Pose& p) { return btTransform(to_bt(p.orientation.normalized()), to_bt(p.position_m)); }

// Bullet's default collision margin (4 cm) is larger than the robot's width.
constexpr double kCollisionMargin_m = 5e-4;

Vec3 shape_inertia(const Shape& s, double mass_kg) {
  switch (s.kind) {
    case ShapeKind::Sphere: {
      double i = 0.4 * mass_kg * s.radius_m * s.radius_m;
      return Vec3(i, i, i);
    }
    case ShapeKind::Box: {
      Vec3 d = 2.0 * s.half_extents_m;
      return mass_kg / 12.0 * Vec3(d.y() * d.y() + d.z() * d.z(), d.x() * d.x() + d.z() * d.z(),
                                   d.x() * d.x() + d.y() * d.y());
    }
    case ShapeKind::SegmentPrism: {
      // The prism as a box of its overall plan (length + width) x width x
      // height: within a few percent of the rounded outline, and the chain's
      // dynamics are dominated by the joints and the medium.
      double lx = s.length_m + s.width_m, ly = s.width_m, lz = s.height_m;
      return mass_kg / 12.0 * Vec3(ly * ly + lz * lz, lx * lx + lz * lz, lx * lx + ly * ly);
    }
  }
  return Vec3::Ones() * mass_kg * 1e-4;
}

void apply_motion(btRigidBody* rb, MotionMode motion, bool kinematic) {
  if (kinematic) {
    // Bullet integrates the velocity we set; zero factors make forces and
    // constraint impulses leave it unchanged (infinite mass for the solver).
    rb->setLinearFactor(btVector3(0, 0, 0));
    rb->setAngularFactor(btVector3(0, 0, 0));
    return;
  }
  switch (motion) {
    case MotionMode::FixedDepth:
      rb->setLinearFactor(btVector3(1, 1, 0));
      rb->setAngularFactor(btVector3(0, 0, 1));
      break;
    case MotionMode::FreeHeave:
      rb->setLinearFactor(btVector3(1, 1, 1));
      rb->setAngularFactor(btVector3(0, 0, 1));
      break;
    case MotionMode::Free:
      rb->setLinearFactor(btVector3(1, 1, 1));
      rb->setAngularFactor(btVector3(1, 1, 1));
      break;
  }
}
}  // namespace

struct World::Impl {
  WorldSettings settings;
  std::string output_dir;
  double time_s = 0.0;
  long long step = 0;
  int threads = 0;

  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics;

  struct BodyRecord {
    BodyDesc desc;
    std::unique_ptr<btCollisionShape> shape;
    std::vector<std::unique_ptr<btCollisionShape>> children;
    std::unique_ptr<btDefaultMotionState> motion_state;
    std::unique_ptr<btRigidBody> rb;
    Vec3 force_N = Vec3::Zero(), torque_N_m = Vec3::Zero();            // this step
    Vec3 last_force_N = Vec3::Zero(), last_torque_N_m = Vec3::Zero();  // previous step
  };
  struct JointRecord {
    RevoluteJointDesc desc;
    std::unique_ptr<btHingeConstraint> hinge;
    btJointFeedback feedback{};
    double target_rad = 0.0;
    double torque_N_m = 0.0;
  };
  std::vector<BodyRecord> bodies;
  std::deque<JointRecord> joints;  // stable addresses: Bullet keeps pointers to the feedback
  std::vector<std::unique_ptr<btCollisionShape>> plane_shapes;
  std::vector<std::unique_ptr<btRigidBody>> planes;
  std::vector<RigidPlaneDesc> plane_descs;
  std::string scene_name;
  std::vector<std::unique_ptr<btDefaultMotionState>> plane_states;

  std::vector<JointHandle> actuated_joints;
  bool quiet = false;
  bool resuming = false;
  std::vector<std::shared_ptr<SeriesFile>> series_files;
  struct Service {
    void* object = nullptr;
    std::string owner;
    std::shared_ptr<void> held;  // a published copy the World keeps
  };
  // std::less<>: looked up by the type name without building a string (sensors ask every sample)
  std::map<std::string, Service, std::less<>> services;
  std::set<std::string, std::less<>> services_sought;  // every name find_service_named was asked for
  Summary summary;

  BodyRecord& body(BodyHandle h) {
    if (h.index < 0 || h.index >= static_cast<int>(bodies.size()))
      throw std::logic_error("invalid body handle " + std::to_string(h.index));
    return bodies[h.index];
  }
  const BodyRecord& body(BodyHandle h) const { return const_cast<Impl*>(this)->body(h); }
  JointRecord& joint(JointHandle h) {
    if (h.index < 0 || h.index >= static_cast<int>(joints.size()))
      throw std::logic_error("invalid joint handle " + std::to_string(h.index));
    return joints[h.index];
  }
  const JointRecord& joint(JointHandle h) const { return const_cast<Impl*>(this)->joint(h); }
};

World::World(const WorldSettings& settings, std::string output_dir) : impl_(new Impl) {
  Impl& w = *impl_;
  w.settings = settings;
  w.output_dir = std::move(output_dir);
  w.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<btCollisionDispatcher>(w.collision_config.get());
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  w.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  w.dynamics = std::make_unique<btDiscreteDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(),
                                                         w.solver.get(), w.collision_config.get());
  w.dynamics->setGravity(to_bt(settings.gravity_m_s2));
  w.dynamics->getSolverInfo().m_numIterations = settings.solver_iterations;
  // Two friction directions per contact: sliding friction is then isotropic
  // (and anisotropic friction scales both) rather than one row along the slip.
  w.dynamics->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
}

World::~World() {
  Impl& w = *impl_;
  for (auto& j : w.joints) w.dynamics->removeConstraint(j.hinge.get());
  for (auto& b : w.bodies) w.dynamics->removeRigidBody(b.rb.get());
  for (auto& p : w.planes) w.dynamics->removeRigidBody(p.get());
}

double World::time_s() const { return impl_->time_s; }
double World::dt_s() const { return impl_->settings.dt_s; }
long long World::step_index() const { return impl_->step; }
const WorldSettings& World::settings() const { return impl_->settings; }
Vec3 World::gravity_m_s2() const { return impl_->settings.gravity_m_s2; }

BodyHandle World::create_body(const BodyDesc& desc) {
  Impl& w = *impl_;
  if (!(desc.mass_kg > 0) || !std::isfinite(desc.mass_kg))
    throw std::invalid_argument("body '" + desc.name + "': mass must be positive");
  Impl::BodyRecord rec;
  rec.desc = desc;
  const Shape& s = desc.shape;
  switch (s.kind) {
    case ShapeKind::Sphere:
      rec.shape = std::make_unique<btSphereShape>(s.radius_m);
      break;
    case ShapeKind::Box:
      rec.shape = std::make_unique<btBoxShape>(to_bt(s.half_extents_m));
      break;
    case ShapeKind::SegmentPrism: {
      auto compound = std::make_unique<btCompoundShape>();
      auto core = std::make_unique<btBoxShape>(btVector3(0.5 * s.length_m, 0.5 * s.width_m, 0.5 * s.height_m));
      core->setMargin(kCollisionMargin_m);
      compound->addChildShape(btTransform::getIdentity(), core.get());
      rec.children.push_back(std::move(core));
      for (double sign : {-1.0, 1.0}) {
        auto disc = std::make_unique<btCylinderShapeZ>(btVector3(0.5 * s.width_m, 0.5 * s.width_m, 0.5 * s.height_m));
        disc->setMargin(kCollisionMargin_m);
        btTransform t = btTransform::getIdentity();
        t.setOrigin(btVector3(sign * 0.5 * s.length_m, 0, 0));
        compound->addChildShape(t, disc.get());
        rec.children.push_back(std::move(disc));
      }
      rec.shape = std::move(compound);
      break;
    }
  }
  if (s.kind != ShapeKind::SegmentPrism) rec.shape->setMargin(kCollisionMargin_m);
  Vec3 inertia = desc.inertia_kg_m2.squaredNorm() > 0 ? desc.inertia_kg_m2 : shape_inertia(s, desc.mass_kg);
  rec.motion_state = std::make_unique<btDefaultMotionState>(to_bt(desc.pose));
  btRigidBody::btRigidBodyConstructionInfo info(desc.mass_kg, rec.motion_state.get(), rec.shape.get(),
                                                to_bt(inertia));
  info.m_friction = desc.friction;
  info.m_restitution = 0.0;
  rec.rb = std::make_unique<btRigidBody>(info);
  rec.rb->setActivationState(DISABLE_DEACTIVATION);
  rec.rb->setLinearVelocity(to_bt(desc.linear_velocity_m_s));
  rec.rb->setAngularVelocity(to_bt(desc.angular_velocity_rad_s));
  apply_motion(rec.rb.get(), desc.motion, desc.kinematic);
  int group = desc.collides_with_rigid ? btBroadphaseProxy::DefaultFilter : 0;
  int mask = desc.collides_with_rigid ? btBroadphaseProxy::AllFilter : 0;
  w.dynamics->addRigidBody(rec.rb.get(), group, mask);
  // Bodies of one group (the segments of one robot) never touch each other in
  // Bullet: a chain's end discs overlap their neighbours by design, and the
  // next-but-one's too once a segment is shorter than it is wide.
  if (desc.group != 0)
    for (auto& other : w.bodies)
      if (other.desc.group == desc.group) {
        rec.rb->setIgnoreCollisionCheck(other.rb.get(), true);
        other.rb->setIgnoreCollisionCheck(rec.rb.get(), true);
      }
  w.bodies.push_back(std::move(rec));
  return BodyHandle{static_cast<std::int32_t>(w.bodies.size() - 1)};
}

int World::body_count() const { return static_cast<int>(impl_->bodies.size()); }

BodyHandle World::find_body(const std::string& name) const {
  for (size_t i = 0; i < impl_->bodies.size(); ++i)
    if (impl_->bodies[i].desc.name == name) return BodyHandle{static_cast<std::int32_t>(i)};
  return BodyHandle{};
}

const BodyDesc& World::body_desc(BodyHandle body) const { return impl_->body(body).desc; }

Pose World::body_pose(BodyHandle body) const {
  const btTransform& t = impl_->body(body).rb->getCenterOfMassTransform();
  Pose p;
  p.position_m = to_vec(t.getOrigin());
  p.orientation = to_quat(t.getRotation());
  return p;
}

Vec3 World::body_linear_velocity(BodyHandle body) const {
  return to_vec(impl_->body(body).rb->getLinearVelocity());
}
Vec3 World::body_angular_velocity(BodyHandle body) const {
  return to_vec(impl_->body(body).rb->getAngularVelocity());
}
Vec3 World::body_velocity_at(BodyHandle body, const Vec3& point_m) const {
  const auto& rb = *impl_->body(body).rb;
  Vec3 r = point_m - to_vec(rb.getCenterOfMassPosition());
  return to_vec(rb.getLinearVelocity()) + to_vec(rb.getAngularVelocity()).cross(r);
}

void World::set_body_pose(BodyHandle body, const Pose& pose) {
  auto& rec = impl_->body(body);
  rec.rb->setCenterOfMassTransform(to_bt(pose));
  rec.motion_state->setWorldTransform(to_bt(pose));
  rec.desc.pose = pose;
}

void World::set_body_velocity(BodyHandle body, const Vec3& linear_m_s, const Vec3& angular_rad_s) {
  auto& rec = impl_->body(body);
  rec.rb->setLinearVelocity(to_bt(linear_m_s));
  rec.rb->setAngularVelocity(to_bt(angular_rad_s));
}

void World::set_body_kinematic(BodyHandle body, bool kinematic) {
  auto& rec = impl_->body(body);
  rec.desc.kinematic = kinematic;
  apply_motion(rec.rb.get(), rec.desc.motion, kinematic);
}

void World::set_body_motion(BodyHandle body, MotionMode motion) {
  auto& rec = impl_->body(body);
  rec.desc.motion = motion;
  apply_motion(rec.rb.get(), motion, rec.desc.kinematic);
}

void World::add_force(BodyHandle body, const Vec3& force_N, const Vec3& point_m) {
  auto& rec = impl_->body(body);
  Vec3 r = point_m - to_vec(rec.rb->getCenterOfMassPosition());
  Vec3 torque = r.cross(force_N);
  rec.force_N += force_N;
  rec.torque_N_m += torque;
  rec.rb->applyCentralForce(to_bt(force_N));
  rec.rb->applyTorque(to_bt(torque));
}

void World::add_central_force(BodyHandle body, const Vec3& force_N) {
  auto& rec = impl_->body(body);
  rec.force_N += force_N;
  rec.rb->applyCentralForce(to_bt(force_N));
}

void World::add_torque(BodyHandle body, const Vec3& torque_N_m) {
  auto& rec = impl_->body(body);
  rec.torque_N_m += torque_N_m;
  rec.rb->applyTorque(to_bt(torque_N_m));
}

Vec3 World::body_applied_force(BodyHandle body) const { return impl_->body(body).last_force_N; }
Vec3 World::body_applied_torque(BodyHandle body) const { return impl_->body(body).last_torque_N_m; }

bool World::pending_forces_finite() const {
  for (const auto& b : impl_->bodies)
    if (!b.force_N.allFinite() || !b.torque_N_m.allFinite()) return false;
  return true;
}

JointHandle World::create_revolute_joint(const RevoluteJointDesc& desc) {
  Impl& w = *impl_;
  auto& a = w.body(desc.parent);
  auto& b = w.body(desc.child);
  // Built in place: Bullet keeps a pointer to the record's feedback.
  auto& stored = w.joints.emplace_back();
  stored.desc = desc;
  Vec3 axis = desc.axis_local.normalized();
  stored.hinge = std::make_unique<btHingeConstraint>(*a.rb, *b.rb, to_bt(desc.pivot_in_parent_m),
                                                     to_bt(desc.pivot_in_child_m), to_bt(axis), to_bt(axis));
  stored.hinge->enableFeedback(true);
  stored.hinge->setJointFeedback(&stored.feedback);
  stored.hinge->enableAngularMotor(true, 0.0, desc.max_torque_N_m * w.settings.dt_s);
  // Linked segments do not collide with each other (their end discs overlap).
  w.dynamics->addConstraint(stored.hinge.get(), true);
  return JointHandle{static_cast<std::int32_t>(w.joints.size() - 1)};
}

int World::joint_count() const { return static_cast<int>(impl_->joints.size()); }

double World::joint_angle_rad(JointHandle joint) const {
  // Bullet's hinge angle is the parent's rotation relative to the child; the
  // SDK's is the child's relative to the parent (counter-clockwise positive).
  return -impl_->joint(joint).hinge->getHingeAngle();
}

double World::joint_velocity_rad_s(JointHandle joint) const {
  const auto& j = impl_->joint(joint);
  const btRigidBody& a = j.hinge->getRigidBodyA();
  const btRigidBody& b = j.hinge->getRigidBodyB();
  btVector3 axis = a.getCenterOfMassTransform().getBasis() * to_bt(j.desc.axis_local.normalized());
  return (b.getAngularVelocity() - a.getAngularVelocity()).dot(axis);
}

void World::set_joint_target(JointHandle joint, double angle_rad) {
  impl_->joint(joint).target_rad = angle_rad;
}
double World::joint_target_rad(JointHandle joint) const { return impl_->joint(joint).target_rad; }
double World::joint_torque_N_m(JointHandle joint) const { return impl_->joint(joint).torque_N_m; }

void World::add_rigid_plane(const RigidPlaneDesc& desc) {
  Impl& w = *impl_;
  Vec3 n = desc.normal.normalized();
  auto shape = std::make_unique<btStaticPlaneShape>(to_bt(n), desc.offset_m);
  auto state = std::make_unique<btDefaultMotionState>(btTransform::getIdentity());
  btRigidBody::btRigidBodyConstructionInfo info(0.0, state.get(), shape.get());
  info.m_friction = desc.friction;
  info.m_restitution = 0.0;
  auto rb = std::make_unique<btRigidBody>(info);
  w.dynamics->addRigidBody(rb.get());
  if ((desc.anisotropic_friction - Vec3::Ones()).norm() > 0) {
    for (auto& b : w.bodies)
      b.rb->setAnisotropicFriction(to_bt(desc.anisotropic_friction),
                                   btCollisionObject::CF_ANISOTROPIC_FRICTION);
  }
  w.plane_descs.push_back(desc);
  w.plane_shapes.push_back(std::move(shape));
  w.plane_states.push_back(std::move(state));
  w.planes.push_back(std::move(rb));
}

int World::rigid_plane_count() const { return static_cast<int>(impl_->plane_descs.size()); }
const RigidPlaneDesc& World::rigid_plane(int index) const { return impl_->plane_descs.at(index); }
const RevoluteJointDesc& World::joint_desc(JointHandle joint) const { return impl_->joint(joint).desc; }
const std::string& World::scene_name() const { return impl_->scene_name; }
void World::set_scene_name(const std::string& name) { impl_->scene_name = name; }

void World::set_actuated_joints(const std::vector<JointHandle>& joints) { impl_->actuated_joints = joints; }
const std::vector<JointHandle>& World::actuated_joints() const { return impl_->actuated_joints; }

void World::offer_service_named(const char* type_name, void* object, const std::string& owner,
                                std::shared_ptr<void> held) {
  auto& slot = impl_->services[type_name];
  if (slot.object && slot.object != object)
    throw InputError("both " + slot.owner + " and " + owner + " offer the service " + type_name +
                     ": a scene may hold only one of them");
  slot.object = object;
  slot.owner = owner;
  slot.held = std::move(held);
}

void* World::find_service_named(const char* type_name) const {
  impl_->services_sought.emplace(type_name);
  auto it = impl_->services.find(std::string_view(type_name));
  return it == impl_->services.end() ? nullptr : it->second.object;
}

bool World::service_sought_named(const char* type_name) const {
  return impl_->services_sought.count(std::string_view(type_name)) > 0;
}

void World::log(LogLevel level, const std::string& source, const std::string& text) const {
  if (impl_->quiet && (level == LogLevel::Info || level == LogLevel::Debug)) return;
  log_message(level, source, text);
}
bool World::quiet() const { return impl_->quiet; }
bool World::stop_requested() const { return stop_requests() > 0; }
void World::set_quiet(bool quiet) { impl_->quiet = quiet; }

std::string World::output_path(const std::string& relative_path) const {
  if (impl_->output_dir.empty()) return "";
  const std::string path = impl_->output_dir + "/" + relative_path;
  const auto slash = path.rfind('/');
  make_directories(path.substr(0, slash));
  return path;
}

Summary& World::summary() { return impl_->summary; }
const std::string& World::output_dir() const { return impl_->output_dir; }

Series World::open_series(const std::string& name, const std::vector<std::string>& columns) {
  if (impl_->output_dir.empty()) return Series("", columns);
  std::string dir = impl_->output_dir + "/series";
  make_directories(dir);
  std::string path = dir + "/" + name + ".csv";
  if (impl_->resuming) {
    auto file = std::make_shared<SeriesFile>();
    file->path = path;
    file->file = std::fopen(path.c_str(), "r+");
    if (file->file) {
      std::fseek(file->file, 0, SEEK_END);
      impl_->series_files.push_back(file);
      return Series::resume(file, columns);
    }
  }
  Series series(path, columns);
  impl_->series_files.push_back(series.file());
  return series;
}

void World::set_resuming(bool resuming) { impl_->resuming = resuming; }
bool World::resuming() const { return impl_->resuming; }

void World::save_state(StateWriter& out) const {
  const Impl& w = *impl_;
  out.value(w.time_s);
  out.value(w.step);
  out.value<std::uint64_t>(w.bodies.size());
  for (const auto& b : w.bodies) {
    const btTransform& t = b.rb->getCenterOfMassTransform();
    const btQuaternion q = t.getRotation();
    double state[13] = {t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z(), q.w(), q.x(), q.y(), q.z(),
                        b.rb->getLinearVelocity().x(), b.rb->getLinearVelocity().y(), b.rb->getLinearVelocity().z(),
                        b.rb->getAngularVelocity().x(), b.rb->getAngularVelocity().y(),
                        b.rb->getAngularVelocity().z()};
    out.bytes(state, sizeof state);
    // The exact basis, not only the quaternion: rebuilding it from the
    // quaternion differs in the last bit.
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out.value(t.getBasis()[r][c]);
    out.value(b.desc.kinematic);
    out.value(static_cast<int>(b.desc.motion));
    out.bytes(b.last_force_N.data(), 3 * sizeof(double));
    out.bytes(b.last_torque_N_m.data(), 3 * sizeof(double));
  }
  out.value<std::uint64_t>(w.joints.size());
  for (const auto& j : w.joints) {
    out.value(j.target_rad);
    out.value(j.torque_N_m);
  }
  out.value<std::uint64_t>(w.series_files.size());
  for (const auto& f : w.series_files) {
    std::fflush(f->file);
    out.string(f->path.substr(f->path.rfind('/') + 1));
    out.value<std::int64_t>(std::ftell(f->file));
  }
}

void World::load_state(StateReader& in) {
  Impl& w = *impl_;
  // A checkpoint passes its checksum, but may still be hand-edited or from a
  // buggy writer: everything read is checked before it is used.
  auto corrupt = [](const std::string& what) { return InputError("checkpoint " + what + " (corrupt)"); };
  in.value(w.time_s);
  in.value(w.step);
  if (!std::isfinite(w.time_s) || w.time_s < 0 || w.step < 0)
    throw corrupt("clock is not a time (t = " + std::to_string(w.time_s) + " s, step " + std::to_string(w.step) + ")");
  auto n_bodies = in.value<std::uint64_t>();
  if (n_bodies != w.bodies.size())
    throw InputError("checkpoint has " + std::to_string(n_bodies) + " bodies, the scene builds " +
                     std::to_string(w.bodies.size()) + ": it belongs to another scene");
  for (auto& b : w.bodies) {
    double s[13];
    in.bytes(s, sizeof s);
    btMatrix3x3 basis;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) basis[r][c] = in.value<double>();
    bool finite = true;
    for (double v : s) finite = finite && std::isfinite(v);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(basis[r][c]);
    if (!finite) throw corrupt("state of body '" + b.desc.name + "' is not finite");
    btTransform t(basis, btVector3(s[0], s[1], s[2]));
    b.rb->setCenterOfMassTransform(t);
    b.motion_state->setWorldTransform(t);
    b.rb->setLinearVelocity(btVector3(s[7], s[8], s[9]));
    b.rb->setAngularVelocity(btVector3(s[10], s[11], s[12]));
    in.value(b.desc.kinematic);
    const int motion = in.value<int>();
    if (motion < static_cast<int>(MotionMode::FixedDepth) || motion > static_cast<int>(MotionMode::Free))
      throw corrupt("motion mode " + std::to_string(motion) + " of body '" + b.desc.name + "'");
    b.desc.motion = static_cast<MotionMode>(motion);
    apply_motion(b.rb.get(), b.desc.motion, b.desc.kinematic);
    in.bytes(b.last_force_N.data(), 3 * sizeof(double));
    in.bytes(b.last_torque_N_m.data(), 3 * sizeof(double));
    if (!b.last_force_N.allFinite() || !b.last_torque_N_m.allFinite())
      throw corrupt("force on body '" + b.desc.name + "' is not finite");
  }
  auto n_joints = in.value<std::uint64_t>();
  if (n_joints != w.joints.size()) throw InputError("checkpoint joints do not match the scene");
  for (auto& j : w.joints) {
    in.value(j.target_rad);
    in.value(j.torque_N_m);
    if (!std::isfinite(j.target_rad) || !std::isfinite(j.torque_N_m)) throw corrupt("joint state is not finite");
  }
  auto n_series = in.value<std::uint64_t>();
  for (auto& f : w.series_files) std::fflush(f->file);
  for (std::uint64_t i = 0; i < n_series; ++i) {
    std::string name;
    in.string(name);
    auto size = in.value<std::int64_t>();
    // Only a plain file name in series/: a name with a '/' (or "..") would
    // cut back a file anywhere the user may write.
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
        name.find('\0') != std::string::npos)
      throw corrupt("names a series file that is not a file name");
    if (size < 0) throw corrupt("series length of " + name + " is negative");
    if (w.output_dir.empty()) continue;
    std::string path = w.output_dir + "/series/" + name;
    // The series were flushed when the checkpoint was written: a file now
    // shorter lost rows, and cutting it "back" would pad it with zero bytes.
    struct stat st;
    if (stat(path.c_str(), &st) == 0 && st.st_size < size)
      throw InputError("checkpoint: " + path + " is shorter (" + std::to_string(st.st_size) +
                       " bytes) than when the checkpoint was written (" + std::to_string(size) +
                       " bytes): the run directory was changed since");
    bool done = false;
    for (auto& f : w.series_files) {
      if (f->path != path) continue;
      std::fflush(f->file);
      if (ftruncate(fileno(f->file), size) != 0)
        throw SimulationError("cannot cut " + path + " back to the checkpoint: " + std::strerror(errno));
      std::fseek(f->file, 0, SEEK_END);
      done = true;
    }
    if (!done && truncate(path.c_str(), size) != 0 && errno != ENOENT)
      throw SimulationError("cannot cut " + path + " back to the checkpoint: " + std::strerror(errno));
  }
}

int World::threads() const { return impl_->threads > 0 ? impl_->threads : omp_get_max_threads(); }
void World::set_threads(int threads) {
  impl_->threads = threads;
  if (threads > 0) omp_set_num_threads(threads);
}

void World::step_bodies() {
  Impl& w = *impl_;
  const double dt = w.settings.dt_s;
  for (auto& j : w.joints) {
    // Position control: the motor drives the joint to its target within the
    // step, limited by the motor's torque.
    j.hinge->setMotorTarget(-j.target_rad, dt);  // Bullet's sign: see joint_angle_rad
    j.feedback = btJointFeedback();
  }
  w.dynamics->stepSimulation(dt, 0);
  for (auto& j : w.joints) {
    // Torque about the pivot on the child: the pivot rows' forces pass
    // through the pivot, so what is left about the axis is the motor's.
    const btRigidBody& b = j.hinge->getRigidBodyB();
    btVector3 pivot = b.getCenterOfMassTransform() * to_bt(j.desc.pivot_in_child_m);
    btVector3 r = pivot - b.getCenterOfMassPosition();
    btVector3 torque_about_pivot = j.feedback.m_appliedTorqueBodyB - r.cross(j.feedback.m_appliedForceBodyB);
    btVector3 axis = b.getCenterOfMassTransform().getBasis() * to_bt(j.desc.axis_local.normalized());
    j.torque_N_m = torque_about_pivot.dot(axis);
  }
  for (auto& b : w.bodies) {
    b.last_force_N = b.force_N;
    b.last_torque_N_m = b.torque_N_m;
    b.force_N.setZero();
    b.torque_N_m.setZero();
  }
  w.step += 1;
  w.time_s = w.step * dt;
}

void World::check_bodies() const {
  const Impl& w = *impl_;
  for (const auto& b : w.bodies) {
    Vec3 p = to_vec(b.rb->getCenterOfMassPosition());
    Vec3 v = to_vec(b.rb->getLinearVelocity());
    Vec3 om = to_vec(b.rb->getAngularVelocity());
    char when[64];
    std::snprintf(when, sizeof when, " at t = %.6g s (step %lld)", w.time_s, w.step);
    if (!p.allFinite() || !v.allFinite() || !om.allFinite())
      throw SimulationError("body '" + b.desc.name + "' has a non-finite position or velocity" + when +
                            ": the simulation went unstable (try a smaller world.dt_s)");
    for (int k = 0; k < 3; ++k) {
      if (p[k] < w.settings.domain_min_m[k] || p[k] > w.settings.domain_max_m[k]) {
        char pos[96];
        std::snprintf(pos, sizeof pos, " (%.4g, %.4g, %.4g) m", p.x(), p.y(), p.z());
        throw SimulationError("body '" + b.desc.name + "' left the domain at" + pos + when);
      }
    }
  }
}

}  // namespace scincus
