#pragma once
// The one place where Hierarch's state and generalised-force conventions
// (docs/conventions.md) meet Bullet's: which Bullet link carries which joint,
// how the floating base's body twist maps to Bullet's world velocity of the
// root centre of mass, and how a base wrench maps to Bullet's base force and
// torque. Used by the dynamics oracle and by the simulation world. Every
// method is allocation-free.
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <string>
#include <vector>

#include "hierarch/model/model.hpp"
#include "hierarch/sandbox/bullet_multibody_builder.hpp"

namespace hierarch::sandbox {

class BulletStateMapping {
 public:
  /// Throws ModelError (naming `source`) when a Hierarch joint has no Bullet link.
  BulletStateMapping(const Model& model, const BulletMultiBody& bullet, const std::string& source);

  /// Hierarch (q, v) -> Bullet base pose, base velocity and joint coordinates.
  void writeState(btMultiBody& mb, const VectorX& q, const VectorX& v) const;
  /// Bullet -> Hierarch (q, v); q and v must already have sizes nq and nv.
  void readState(const btMultiBody& mb, VectorX& q, VectorX& v) const;
  /// Adds generalised forces (nv: base wrench in the base frame, then joint
  /// torques) at configuration q. Does not clear Bullet's accumulators.
  void addGeneralizedForces(btMultiBody& mb, const VectorX& q, const VectorX& tau) const;
  /// Adds the actuated joint torques (size model.numActuated()).
  void addActuatedTorques(btMultiBody& mb, const VectorX& tau_actuated) const;
  /// Adds m g to the base and every link.
  void addGravity(btMultiBody& mb, const Vector3& gravity) const;
  /// Bullet's accelerations (the velocity change of a dt = 1 ABA step) -> Hierarch qdd.
  void bulletToHierarchAcceleration(const VectorX& q, const VectorX& v, const VectorX& delta,
                                    const btMultiBody& mb, VectorX& qdd) const;

  /// Bullet link of a Hierarch body with one degree of freedom (-1 otherwise).
  int bodyLink(int body) const { return body_link_[body]; }
  /// Bullet link of a URDF link name (-1 for the base link, -2 when unknown).
  int linkOfUrdfLink(const std::string& urdf_link) const;
  /// URDF link frame in world coordinates, from Bullet's cached link transforms
  /// (call btMultiBody::forwardKinematics or step the world first).
  Transform urdfLinkPose(const btMultiBody& mb, int bullet_link) const;

 private:
  const Model& model_;
  const BulletMultiBody& bullet_;
  std::vector<int> body_link_;
};

}  // namespace hierarch::sandbox
