#include "hierarch/sandbox/simulation_world.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hierarch/model/model_error.hpp"

namespace hierarch::sandbox {
namespace {

btVector3 toBullet(const Vector3& x) { return btVector3(x.x(), x.y(), x.z()); }
Vector3 fromBullet(const btVector3& x) { return Vector3(x.x(), x.y(), x.z()); }
Matrix3 fromBullet(const btMatrix3x3& r) {
  Matrix3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}

// Force (world axes) of one manifold point's last solve on the robot: the
// solver applies the impulses along the normal on B and the friction
// directions to body A (and their opposite to B).
Vector3 contactForceOnRobot(const btManifoldPoint& pt, bool robot_on_a, double period) {
  const double sign = robot_on_a ? 1.0 : -1.0;
  const btVector3 impulse = pt.m_normalWorldOnB * pt.getAppliedImpulse() +
                            pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                            pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
  return sign / period * fromBullet(impulse);
}

BulletMultiBody buildRobot(const Model& model, const std::string& urdf_path) {
  if (sizeof(btScalar) != 8)
    throw std::runtime_error("the Bullet sandbox needs Bullet in double precision (sizeof(btScalar) = " +
                             std::to_string(sizeof(btScalar)) + "); build against bullet-float64");
  return buildBulletMultiBody(urdf_path, model.base == BaseType::Fixed);
}

}  // namespace

SimulationWorld::SimulationWorld(const Model& model, const std::string& urdf_path, const SimulationOptions& options)
    : model_(model),
      options_(options),
      collision_config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(collision_config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btMultiBodyConstraintSolver>()),
      world_(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                        collision_config_.get())),
      robot_(buildRobot(model, urdf_path)),
      mapping_(model, robot_, urdf_path),
      tau_(VectorX::Zero(model.numActuated())) {
  if (!(options.period > 0.0)) throw std::invalid_argument("SimulationWorld: the period must be positive");
  if (options.substeps < 1) throw std::invalid_argument("SimulationWorld: substeps must be at least 1");
  world_->setGravity(options.gravity ? toBullet(model.gravity) : btVector3(0, 0, 0));
  btMultiBody& mb = *robot_.multibody;
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setMaxCoordinateVelocity(1e30);
  mb.setUseGyroTerm(true);
  mb.setCanSleep(false);
  for (int l = 0; l < mb.getNumLinks(); ++l) {
    mb.getLink(l).m_jointDamping = 0.0;
    mb.getLink(l).m_jointFriction = 0.0;
  }
  world_->addMultiBody(&mb);
  colliders_ = attachLinkColliders(robot_, urdf_path, *world_, options.robot_friction);
  if (options.joint_end_stops) addJointEndStops();
  syncKinematics();
}

// Link transforms AND their colliders' world transforms: Bullet's
// forwardKinematics() moves the links only; without the colliders' update the
// first collision detection after a state is written sees every link collider
// where it was before (at the world origin for a new robot: deep in the floor).
void SimulationWorld::syncKinematics() {
  world_->forwardKinematics();
  for (int b = 0; b < world_->getNumMultibodies(); ++b)
    world_->getMultiBody(b)->updateCollisionObjectWorldTransforms(scratch_rotations_, scratch_origins_);
}

void SimulationWorld::addRobotCollider(const RobotColliderSpec& spec) {
  const int link = robotLink(spec.frame);
  if (link < -1) throw ModelError("robot collider: unknown robot frame '" + spec.frame + "'");
  std::unique_ptr<btCollisionShape> shape;
  switch (spec.type) {
    case RobotColliderSpec::Type::Box:
      shape = std::make_unique<btBoxShape>(toBullet(spec.size / 2));
      break;
    case RobotColliderSpec::Type::Sphere:
      shape = std::make_unique<btSphereShape>(spec.radius);
      break;
    case RobotColliderSpec::Type::Cylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(spec.radius, spec.radius, spec.length / 2));
      break;
  }
  addLinkPrimitive(robot_, colliders_, *world_, link, std::move(shape), spec.pose, options_.robot_friction);
  syncKinematics();
}

int SimulationWorld::robotContactLink(const std::string& frame) const {
  int link = robotLink(frame);
  const btMultiBody& mb = *robot_.multibody;
  while (link >= 0 && (mb.getLink(link).m_collider == nullptr || mb.getLink(link).m_collider->getUserIndex() == kAnchorTag))
    link = mb.getParent(link);
  return link;
}

void SimulationWorld::setExternalForce(int robot_link, const Vector3& force, const Vector3& point) {
  if (robot_link < -1 || robot_link >= robot_.multibody->getNumLinks() || !force.allFinite() || !point.allFinite())
    throw std::invalid_argument("SimulationWorld::setExternalForce: bad link or non-finite force");
  external_link_ = robot_link;
  external_force_ = force;
  external_point_ = point;
}

void SimulationWorld::applyExternalForce() {
  if (external_link_ == kNoLink) return;
  btMultiBody& mb = *robot_.multibody;
  const btVector3 f = toBullet(external_force_);
  // Bullet applies link forces at the link's centre of mass: add the moment of the offset.
  if (external_link_ == -1) {
    mb.addBaseForce(f);
    mb.addBaseTorque((toBullet(external_point_) - mb.getBasePos()).cross(f));
  } else {
    const btVector3 com = mb.getLink(external_link_).m_cachedWorldTransform.getOrigin();
    mb.addLinkForce(external_link_, f);
    mb.addLinkTorque(external_link_, (toBullet(external_point_) - com).cross(f));
  }
}

void SimulationWorld::addJointEndStops() {
  for (int i = 0; i < static_cast<int>(model_.bodies.size()); ++i) {
    const Body& b = model_.bodies[static_cast<std::size_t>(i)];
    if (b.nq != 1 || b.nv != 1) continue;
    const double lo = model_.lower_position[b.idx_q], hi = model_.upper_position[b.idx_q];
    const auto link = robot_.joint_links.find(b.joint_name);
    if (!std::isfinite(lo) || !std::isfinite(hi) || link == robot_.joint_links.end()) continue;
    // Bullet solves a link's constraints in the simulation island of its
    // collider: a link without one (mesh-only URDF collisions) gets an empty
    // anchor that collides with nothing, or its end stop would be ignored.
    btMultibodyLink& bullet_link = robot_.multibody->getLink(link->second);
    if (bullet_link.m_collider == nullptr) {
      auto anchor = std::make_unique<btMultiBodyLinkCollider>(robot_.multibody.get(), link->second);
      anchor->setCollisionShape(&anchor_shape_);
      anchor->setUserIndex(kAnchorTag);
      world_->addCollisionObject(anchor.get(), 0, 0);
      bullet_link.m_collider = anchor.get();
      anchors_.push_back(std::move(anchor));
    }
    end_stops_.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(robot_.multibody.get(), link->second, lo, hi));
    world_->addMultiBodyConstraint(end_stops_.back().get());
  }
}

SimulationWorld::~SimulationWorld() {
  for (auto& c : end_stops_) world_->removeMultiBodyConstraint(c.get());
  for (auto& a : anchors_) world_->removeCollisionObject(a.get());
  for (Object& o : objects_)
    if (o.body) world_->removeCollisionObject(o.body.get());
  objects_.clear();  // spring tables remove themselves
  for (auto& c : colliders_.colliders) world_->removeCollisionObject(c.get());
  for (FtSensorLink& f : ft_sensors_) robot_.multibody->getLink(f.link).m_jointFeedback = nullptr;
  world_->removeMultiBody(robot_.multibody.get());
}

int SimulationWorld::objectIndex(const std::string& name) const {
  for (int i = 0; i < numObjects(); ++i)
    if (objects_[i].spec.name == name) return i;
  return -1;
}

int SimulationWorld::addObject(const SceneObjectSpec& spec) {
  if (objectIndex(spec.name) >= 0) throw std::invalid_argument("scene object '" + spec.name + "' declared twice");
  Object o;
  o.spec = spec;
  switch (spec.type) {
    case SceneObjectSpec::Type::Plane: {
      o.spec.normal = spec.normal.normalized();
      o.shape = std::make_unique<btStaticPlaneShape>(toBullet(o.spec.normal), spec.offset);
      break;
    }
    case SceneObjectSpec::Type::Box: {
      o.shape = std::make_unique<btBoxShape>(toBullet(spec.size / 2));
      break;
    }
    case SceneObjectSpec::Type::SpringTable:
      o.table = std::make_unique<SpringTable>(spec.table, spec.friction, *world_);
      o.collider = o.table->collider();
      break;
  }
  if (o.shape) {
    o.body = std::make_unique<btCollisionObject>();
    o.body->setCollisionShape(o.shape.get());
    o.body->setFriction(spec.friction);
    if (spec.type == SceneObjectSpec::Type::Box) {
      const Eigen::Quaterniond quat(spec.pose.rotation);
      o.body->setWorldTransform(
          btTransform(btQuaternion(quat.x(), quat.y(), quat.z(), quat.w()), toBullet(spec.pose.translation)));
    }
    o.body->setCollisionFlags(o.body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    if (spec.collision)
      world_->addCollisionObject(o.body.get(), btBroadphaseProxy::StaticFilter,
                                 btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    else
      o.body.reset();  // geometry only
    o.collider = o.body.get();
  }
  objects_.push_back(std::move(o));
  syncKinematics();
  return numObjects() - 1;
}

void SimulationWorld::setRobotState(const RobotState& state) {
  mapping_.writeState(*robot_.multibody, state.q, state.v);
  syncKinematics();
}

void SimulationWorld::readRobotState(RobotState& state) const {
  mapping_.readState(*robot_.multibody, state.q, state.v);
}

void SimulationWorld::setTorques(const VectorX& tau) { tau_ = tau; }

void SimulationWorld::step() {
  btMultiBody& mb = *robot_.multibody;
  const double h = substepLength();
  for (int k = 0; k < options_.substeps; ++k) {
    // The F/T readings balance the contact impulses of the last Bullet step.
    if (!ft_sensors_.empty() && k + 1 == options_.substeps) linkVelocities(omega_before_, vel_before_);
    mb.clearForcesAndTorques();
    mapping_.addActuatedTorques(mb, tau_);
    applyExternalForce();
    for (Object& o : objects_)
      if (o.table) o.table->applySpringForce();
    // One internal step of exactly h (no interpolation); the world adds
    // gravity to every multibody and clears the forces after it.
    world_->stepSimulation(h, 0, h);
    syncKinematics();
  }
  time_ += options_.period;
  if (!ft_sensors_.empty()) updateFtReadings();
}

// Calls visit(point, robot_on_a, link) for every touching point (distance
// within the manifold's processing threshold) between a robot link — `robot_link`,
// or any with kAllLinks — and `object` (nullptr: any other collider); robot_on_a
// tells which side of the manifold the robot is on, link is the robot's Bullet
// link (-1 the base).
template <typename Visit>
void SimulationWorld::forEachRobotContact(int robot_link, const btCollisionObject* object, Visit&& visit) const {
  const auto is_robot = [&](const btCollisionObject* c) {
    const btMultiBodyLinkCollider* link = btMultiBodyLinkCollider::upcast(c);
    return link != nullptr && link->m_multiBody == robot_.multibody.get() &&
           (robot_link == kAllLinks || link->m_link == robot_link);
  };
  const auto link_of = [](const btCollisionObject* c) { return btMultiBodyLinkCollider::upcast(c)->m_link; };
  for (int m = 0; m < dispatcher_->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher_->getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    bool robot_on_a;
    if (object != nullptr) {
      if (b == object && is_robot(a))
        robot_on_a = true;
      else if (a == object && is_robot(b))
        robot_on_a = false;
      else
        continue;
    } else if (is_robot(a)) {
      robot_on_a = true;
    } else if (is_robot(b)) {
      robot_on_a = false;
    } else {
      continue;
    }
    const int link = link_of(robot_on_a ? a : b);
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      if (pt.getDistance() <= manifold->getContactProcessingThreshold()) visit(pt, robot_on_a, link);
    }
  }
}

double SimulationWorld::normalContactForce(int robot_link, int object) const {
  const btCollisionObject* target = objects_[object].collider;
  if (target == nullptr) return 0.0;
  double total = 0.0;
  forEachRobotContact(robot_link, target, [&](const btManifoldPoint& pt, bool, int) {
    total += pt.getAppliedImpulse() / substepLength();
  });
  return total;
}

Vector3 SimulationWorld::contactForce(int robot_link, int object, Vector3* centroid) const {
  const btCollisionObject* target = objects_[object].collider;
  Vector3 total = Vector3::Zero(), weighted = Vector3::Zero();
  double weight = 0.0;
  if (target != nullptr) {
    forEachRobotContact(robot_link, target, [&](const btManifoldPoint& pt, bool robot_on_a, int) {
      total += contactForceOnRobot(pt, robot_on_a, substepLength());
      const btVector3& at = robot_on_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
      const double w = pt.getAppliedImpulse();
      weighted += w * Vector3(at.x(), at.y(), at.z());
      weight += w;
    });
  }
  if (centroid != nullptr) *centroid = weight > 0.0 ? Vector3(weighted / weight) : Vector3::Zero();
  return total;
}

void SimulationWorld::linkContacts(int object, std::vector<LinkContact>& per_link) const {
  std::fill(per_link.begin(), per_link.end(), LinkContact());
  const btCollisionObject* target = objects_[object].collider;
  if (target == nullptr) return;
  forEachRobotContact(kAllLinks, target, [&](const btManifoldPoint& pt, bool robot_on_a, int link) {
    LinkContact& c = per_link[link + 1];
    c.force += contactForceOnRobot(pt, robot_on_a, substepLength());
    const double w = pt.getAppliedImpulse();
    const Vector3 at = fromBullet(robot_on_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
    // Running weighted mean of the points (the weight of the points so far: normal_impulse).
    if (w > 0.0) c.point += (w / (c.normal_impulse + w)) * (at - c.point);
    c.normal_impulse += std::max(w, 0.0);
  });
}

int SimulationWorld::addFtSensor(const std::string& fixed_joint) {
  const auto it = robot_.fixed_joint_links.find(fixed_joint);
  if (it == robot_.fixed_joint_links.end())
    throw ModelError("F/T sensor '" + fixed_joint + "': not a fixed joint of the robot's URDF");
  for (const FtSensorLink& f : ft_sensors_)
    if (f.joint == fixed_joint) throw std::invalid_argument("F/T sensor '" + fixed_joint + "' added twice");
  btMultiBody& mb = *robot_.multibody;
  const int n = mb.getNumLinks();
  FtSensorLink f;
  f.joint = fixed_joint;
  f.link = it->second;
  // The sub-tree beyond the sensor: the child link and every link whose
  // parent chain reaches it.
  f.in_subtree.assign(n, 0);
  for (int l = 0; l < n; ++l) {
    int up = l;
    while (up >= 0 && up != f.link) up = mb.getParent(up);
    if (up == f.link) {
      f.in_subtree[l] = 1;
      f.links.push_back(l);
    }
  }
  // Bullet's feedback, kept for bulletJointFeedback() (diagnosis).
  f.feedback = std::make_unique<btMultiBodyJointFeedback>();
  f.feedback->m_reactionForces.setZero();
  mb.getLink(f.link).m_jointFeedback = f.feedback.get();
  ft_sensors_.push_back(std::move(f));
  local_omega_.resize(n + 1);
  local_vel_.resize(n + 1);
  for (std::vector<Vector3>* v : {&omega_before_, &vel_before_, &omega_after_, &vel_after_})
    v->assign(n + 1, Vector3::Zero());
  return numFtSensors() - 1;
}

void SimulationWorld::linkVelocities(std::vector<Vector3>& omega, std::vector<Vector3>& vel) {
  // compTreeLinkVelocities: angular velocity and linear velocity of the
  // Bullet link frame origin (its centre of mass), in the link's axes.
  const btMultiBody& mb = *robot_.multibody;
  mb.compTreeLinkVelocities(&local_omega_[0], &local_vel_[0]);
  omega[0] = fromBullet(mb.getBaseOmega());
  vel[0] = fromBullet(mb.getBaseVel());
  for (int l = 0; l < mb.getNumLinks(); ++l) {
    const btMatrix3x3& world_R_link = mb.getLink(l).m_cachedWorldTransform.getBasis();
    omega[l + 1] = fromBullet(world_R_link * local_omega_[l + 1]);
    vel[l + 1] = fromBullet(world_R_link * local_vel_[l + 1]);
  }
}

// Newton–Euler over each sensor's sub-tree with Bullet's state after the step
// (see ftReading). The velocities before the step were taken at its start, so
// (after − before) / period is the change Bullet made over this step,
// contact impulses included; they and the contact impulses of the same solve
// balance each other.
void SimulationWorld::updateFtReadings() {
  const btMultiBody& mb = *robot_.multibody;
  linkVelocities(omega_after_, vel_after_);
  const Vector3 gravity = fromBullet(world_->getGravity());
  const double inv_dt = 1.0 / substepLength();
  for (FtSensorLink& f : ft_sensors_) {
    f.world_M_sensor = mapping_.urdfLinkPose(mb, f.link);
    const Vector3& o = f.world_M_sensor.translation;
    f.force_world.setZero();
    f.moment_world.setZero();
    for (const int l : f.links) {
      const btTransform& world_M_link = mb.getLink(l).m_cachedWorldTransform;
      const Matrix3 r = fromBullet(world_M_link.getBasis());
      const Vector3 c = fromBullet(world_M_link.getOrigin());
      const Vector3& w = omega_after_[l + 1];
      const Vector3 a = (vel_after_[l + 1] - vel_before_[l + 1]) * inv_dt;
      const Vector3 alpha = (w - omega_before_[l + 1]) * inv_dt;
      const Matrix3 inertia = r * fromBullet(mb.getLinkInertia(l)).asDiagonal() * r.transpose();
      const Vector3 force = mb.getLinkMass(l) * (a - gravity);
      f.force_world += force;
      f.moment_world += inertia * alpha + w.cross(inertia * w) + (c - o).cross(force);
    }
  }
  forEachRobotContact(kAllLinks, nullptr, [&](const btManifoldPoint& pt, bool robot_on_a, int link) {
    if (link < 0) return;  // the base is beyond no sensor
    bool first = true;
    Vector3 fc = Vector3::Zero(), p = Vector3::Zero();
    for (FtSensorLink& f : ft_sensors_) {
      if (!f.in_subtree[link]) continue;
      if (first) {
        fc = contactForceOnRobot(pt, robot_on_a, substepLength());
        p = fromBullet(robot_on_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
        first = false;
      }
      f.force_world -= fc;
      f.moment_world -= (p - f.world_M_sensor.translation).cross(fc);
    }
  });
  for (FtSensorLink& f : ft_sensors_) {
    const Matrix3& world_R_sensor = f.world_M_sensor.rotation;
    f.reading << world_R_sensor.transpose() * f.force_world, world_R_sensor.transpose() * f.moment_world;
  }
}

Vector6 SimulationWorld::bulletJointFeedback(int sensor) const {
  // Bullet (m_jointFeedbackInWorldSpace and m_jointFeedbackInJointFrame off):
  // I^A a + p^A of the child link, the spatial force its joint transmits to
  // the child's sub-tree, m_topVec the force and m_bottomVec the moment about
  // the Bullet link frame (centre of mass, principal axes), in its axes.
  const FtSensorLink& f = ft_sensors_[sensor];
  const btSpatialForceVector& r = f.feedback->m_reactionForces;
  const Transform& urdf_M_bullet = robot_.urdf_M_bullet[f.link + 1];
  const Vector3 force = urdf_M_bullet.rotation * fromBullet(r.m_topVec);
  const Vector3 moment = urdf_M_bullet.rotation * fromBullet(r.m_bottomVec) + urdf_M_bullet.translation.cross(force);
  Vector6 w;
  w << force, moment;
  return w;
}

double SimulationWorld::linkCenterOfPressure(int robot_link, Vector3& cop) const {
  double total = 0.0;
  Vector3 moment = Vector3::Zero();
  forEachRobotContact(robot_link, nullptr, [&](const btManifoldPoint& pt, bool robot_on_a, int) {
    const double f = pt.getAppliedImpulse() / substepLength();
    const btVector3& x = robot_on_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
    total += f;
    moment += f * Vector3(x.x(), x.y(), x.z());
  });
  if (total > 0.0) cop = moment / total;
  return total;
}

int SimulationWorld::robotContactPoints() const {
  int count = 0;
  forEachRobotContact(kAllLinks, nullptr, [&](const btManifoldPoint&, bool, int) { ++count; });
  return count;
}

double SimulationWorld::planeDistance(const Vector3& point, int object) const {
  const SceneObjectSpec& s = objects_[object].spec;
  return s.normal.dot(point) - s.offset;
}

}  // namespace hierarch::sandbox
