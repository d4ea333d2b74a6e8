#include "hierarch/sandbox/simulation_world.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>

#include <stdexcept>

#include "hierarch/model/model_error.hpp"

namespace hierarch::sandbox {
namespace {

btVector3 toBullet(const Vector3& x) { return btVector3(x.x(), x.y(), x.z()); }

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

int SimulationWorld::robotContactLink(const std::string& frame) const {
  int link = robotLink(frame);
  const btMultiBody& mb = *robot_.multibody;
  while (link >= 0 && mb.getLink(link).m_collider == nullptr) link = mb.getParent(link);
  return link;
}

SimulationWorld::~SimulationWorld() {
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
  mb.clearForcesAndTorques();
  mapping_.addActuatedTorques(mb, tau_);
  for (Object& o : objects_)
    if (o.table) o.table->applySpringForce();
  // One internal step of exactly `period` (no interpolation, no substeps);
  // the world adds gravity to every multibody and clears the forces after it.
  world_->stepSimulation(options_.period, 0, options_.period);
  syncKinematics();
  time_ += options_.period;
}

// Calls visit(point, robot_on_a) for every touching point (distance within the
// manifold's processing threshold) between a robot link — `robot_link`, or any
// with kAllLinks — and `object` (nullptr: any other collider); robot_on_a tells
// which side of the manifold the robot is on.
template <typename Visit>
void SimulationWorld::forEachRobotContact(int robot_link, const btCollisionObject* object, Visit&& visit) const {
  const auto is_robot = [&](const btCollisionObject* c) {
    const btMultiBodyLinkCollider* link = btMultiBodyLinkCollider::upcast(c);
    return link != nullptr && link->m_multiBody == robot_.multibody.get() &&
           (robot_link == kAllLinks || link->m_link == robot_link);
  };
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
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      if (pt.getDistance() <= manifold->getContactProcessingThreshold()) visit(pt, robot_on_a);
    }
  }
}

double SimulationWorld::normalContactForce(int robot_link, int object) const {
  const btCollisionObject* target = objects_[object].collider;
  if (target == nullptr) return 0.0;
  double total = 0.0;
  forEachRobotContact(robot_link, target, [&](const btManifoldPoint& pt, bool) {
    total += pt.getAppliedImpulse() / options_.period;
  });
  return total;
}

Vector3 SimulationWorld::contactForce(int robot_link, int object, Vector3* centroid) const {
  const btCollisionObject* target = objects_[object].collider;
  Vector3 total = Vector3::Zero(), weighted = Vector3::Zero();
  double weight = 0.0;
  if (target != nullptr) {
    forEachRobotContact(robot_link, target, [&](const btManifoldPoint& pt, bool robot_on_a) {
      // The solver applies the impulses along the normal on B and the
      // friction directions to body A (and their opposite to B).
      const double sign = robot_on_a ? 1.0 : -1.0;
      const btVector3 impulse = pt.m_normalWorldOnB * pt.getAppliedImpulse() +
                                pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                                pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
      total += sign / options_.period * Vector3(impulse.x(), impulse.y(), impulse.z());
      const btVector3& at = robot_on_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
      const double w = pt.getAppliedImpulse();
      weighted += w * Vector3(at.x(), at.y(), at.z());
      weight += w;
    });
  }
  if (centroid != nullptr) *centroid = weight > 0.0 ? Vector3(weighted / weight) : Vector3::Zero();
  return total;
}

int SimulationWorld::addFtSensor(const std::string& fixed_joint) {
  const auto it = robot_.fixed_joint_links.find(fixed_joint);
  if (it == robot_.fixed_joint_links.end())
    throw ModelError("F/T sensor '" + fixed_joint + "': not a fixed joint of the robot's URDF");
  for (const FtSensorLink& f : ft_sensors_)
    if (f.joint == fixed_joint) throw std::invalid_argument("F/T sensor '" + fixed_joint + "' added twice");
  FtSensorLink f;
  f.joint = fixed_joint;
  f.link = it->second;
  f.feedback = std::make_unique<btMultiBodyJointFeedback>();
  f.feedback->m_reactionForces.setZero();
  robot_.multibody->getLink(f.link).m_jointFeedback = f.feedback.get();
  ft_sensors_.push_back(std::move(f));
  return numFtSensors() - 1;
}

Vector6 SimulationWorld::ftReading(int sensor) const {
  // Bullet (gJointFeedbackInWorldSpace and gJointFeedbackInJointFrame off):
  // I^A a + p^A of the child link, the spatial force its joint transmits to
  // the child's sub-tree, m_topVec the force and m_bottomVec the moment about
  // the Bullet link frame (centre of mass, principal axes), in its axes.
  const FtSensorLink& f = ft_sensors_[sensor];
  const btSpatialForceVector& r = f.feedback->m_reactionForces;
  const Transform& urdf_M_bullet = robot_.urdf_M_bullet[f.link + 1];
  const Vector3 force = urdf_M_bullet.rotation * Vector3(r.m_topVec.x(), r.m_topVec.y(), r.m_topVec.z());
  const Vector3 moment = urdf_M_bullet.rotation * Vector3(r.m_bottomVec.x(), r.m_bottomVec.y(), r.m_bottomVec.z()) +
                         urdf_M_bullet.translation.cross(force);
  Vector6 w;
  w << force, moment;
  return w;
}

double SimulationWorld::linkCenterOfPressure(int robot_link, Vector3& cop) const {
  double total = 0.0;
  Vector3 moment = Vector3::Zero();
  forEachRobotContact(robot_link, nullptr, [&](const btManifoldPoint& pt, bool robot_on_a) {
    const double f = pt.getAppliedImpulse() / options_.period;
    const btVector3& x = robot_on_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
    total += f;
    moment += f * Vector3(x.x(), x.y(), x.z());
  });
  if (total > 0.0) cop = moment / total;
  return total;
}

int SimulationWorld::robotContactPoints() const {
  int count = 0;
  forEachRobotContact(kAllLinks, nullptr, [&](const btManifoldPoint&, bool) { ++count; });
  return count;
}

double SimulationWorld::planeDistance(const Vector3& point, int object) const {
  const SceneObjectSpec& s = objects_[object].spec;
  return s.normal.dot(point) - s.offset;
}

}  // namespace hierarch::sandbox
