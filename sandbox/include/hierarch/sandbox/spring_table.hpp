#pragma once
// A table top riding on a vertical prismatic joint with a spring-damper: a
// second btMultiBody with a fixed base and one prismatic link carrying a box
// collider. Each step applies the joint force -k (x - x0) - c xdot (and the
// world applies gravity to the top when it is on).
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>

#include "hierarch/sandbox/scene_object.hpp"

namespace hierarch::sandbox {

class SpringTable {
 public:
  SpringTable(const SpringTableSpec& spec, double friction, btMultiBodyDynamicsWorld& world);
  ~SpringTable();
  SpringTable(const SpringTable&) = delete;
  SpringTable& operator=(const SpringTable&) = delete;

  /// Adds the spring-damper force for the current state (before each step).
  void applySpringForce();
  /// Height of the top's centre above the base, and its rate.
  double height() const;
  double velocity() const;
  /// World height of the top surface.
  double topSurfaceHeight() const;
  const btCollisionObject* collider() const { return collider_.get(); }
  const SpringTableSpec& spec() const { return spec_; }

 private:
  SpringTableSpec spec_;
  btMultiBodyDynamicsWorld& world_;
  std::unique_ptr<btMultiBody> body_;
  std::unique_ptr<btBoxShape> shape_;
  std::unique_ptr<btMultiBodyLinkCollider> collider_;
};

}  // namespace hierarch::sandbox
