#include "hierarch/sandbox/spring_table.hpp"

namespace hierarch::sandbox {

SpringTable::SpringTable(const SpringTableSpec& spec, double friction, btMultiBodyDynamicsWorld& world)
    : spec_(spec), world_(world) {
  const Vector3& s = spec.top_size;
  const double m = spec.top_mass;
  const btVector3 inertia(m / 12 * (s.y() * s.y() + s.z() * s.z()), m / 12 * (s.x() * s.x() + s.z() * s.z()),
                          m / 12 * (s.x() * s.x() + s.y() * s.y()));
  body_ = std::make_unique<btMultiBody>(1, 0.0, btVector3(0, 0, 0), true, false);
  body_->setBaseWorldTransform(
      btTransform(btQuaternion::getIdentity(), btVector3(spec.base.x(), spec.base.y(), spec.base.z())));
  // Link frame = the top's centre: base + q e_z.
  body_->setupPrismatic(0, m, inertia, -1, btQuaternion::getIdentity(), btVector3(0, 0, 1), btVector3(0, 0, 0),
                        btVector3(0, 0, 0), true);
  body_->finalizeMultiDof();
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setMaxCoordinateVelocity(1e30);
  body_->setCanSleep(false);
  body_->getLink(0).m_jointDamping = 0.0;
  body_->getLink(0).m_jointFriction = 0.0;
  body_->setJointPos(0, spec.initial_height >= 0.0 ? spec.initial_height : spec.rest_height);
  body_->setJointVel(0, 0.0);

  shape_ = std::make_unique<btBoxShape>(btVector3(s.x() / 2, s.y() / 2, s.z() / 2));
  collider_ = std::make_unique<btMultiBodyLinkCollider>(body_.get(), 0);
  collider_->setCollisionShape(shape_.get());
  collider_->setFriction(friction);
  world.addMultiBody(body_.get());
  world.addCollisionObject(collider_.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  body_->getLink(0).m_collider = collider_.get();
}

SpringTable::~SpringTable() {
  world_.removeCollisionObject(collider_.get());
  world_.removeMultiBody(body_.get());
}

void SpringTable::applySpringForce() {
  body_->addJointTorque(0, -spec_.stiffness * (height() - spec_.rest_height) - spec_.damping * velocity());
}

double SpringTable::height() const { return body_->getJointPos(0); }
double SpringTable::velocity() const { return body_->getJointVel(0); }
double SpringTable::topSurfaceHeight() const { return spec_.base.z() + height() + spec_.top_size.z() / 2; }

}  // namespace hierarch::sandbox
