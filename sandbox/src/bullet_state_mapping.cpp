#include "hierarch/sandbox/bullet_state_mapping.hpp"

#include "hierarch/model/configuration.hpp"
#include "hierarch/model/model_error.hpp"

namespace hierarch::sandbox {
namespace {

btVector3 toBullet(const Vector3& x) { return btVector3(x.x(), x.y(), x.z()); }
Vector3 fromBullet(const btVector3& x) { return Vector3(x.x(), x.y(), x.z()); }

Transform fromBullet(const btTransform& t) {
  const btQuaternion r = t.getRotation();
  const Eigen::Quaterniond quat(r.w(), r.x(), r.y(), r.z());
  return Transform(quat.normalized().toRotationMatrix(), fromBullet(t.getOrigin()));
}

}  // namespace

BulletStateMapping::BulletStateMapping(const Model& model, const BulletMultiBody& bullet, const std::string& source)
    : model_(model), bullet_(bullet) {
  body_link_.assign(model.bodies.size(), -1);
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    if (b.nv != 1) continue;
    const auto it = bullet.joint_links.find(b.joint_name);
    if (it == bullet.joint_links.end())
      throw ModelError(source + ": joint '" + b.joint_name + "' has no Bullet counterpart");
    body_link_[i] = it->second;
  }
}

void BulletStateMapping::writeState(btMultiBody& mb, const VectorX& q, const VectorX& v) const {
  const Transform base = basePose(model_, q);
  const Transform& inertial = bullet_.urdf_M_bullet[0];
  const Transform world_M_inertial = base * inertial;
  const Eigen::Quaterniond quat(world_M_inertial.rotation);
  mb.setBaseWorldTransform(btTransform(btQuaternion(quat.x(), quat.y(), quat.z(), quat.w()),
                                       toBullet(world_M_inertial.translation)));
  if (model_.base == BaseType::Floating) {
    const Vector3 vb = v.head<3>(), wb = v.segment<3>(3);
    mb.setBaseOmega(toBullet(base.rotation * wb));
    mb.setBaseVel(toBullet(base.rotation * (vb + wb.cross(inertial.translation))));
  } else {
    mb.setBaseOmega(btVector3(0, 0, 0));
    mb.setBaseVel(btVector3(0, 0, 0));
  }
  for (int i = 0; i < model_.numBodies(); ++i) {
    if (body_link_[i] < 0) continue;
    const Body& b = model_.bodies[i];
    mb.setJointPos(body_link_[i], q[b.idx_q]);
    mb.setJointVel(body_link_[i], v[b.idx_v]);
  }
}

void BulletStateMapping::readState(const btMultiBody& mb, VectorX& q, VectorX& v) const {
  if (model_.base == BaseType::Floating) {
    // Inverse of writeState: base = world_M_inertial * inertial^-1.
    const Transform world_M_inertial = fromBullet(mb.getBaseWorldTransform());
    const Transform& inertial = bullet_.urdf_M_bullet[0];
    const Matrix3 r = world_M_inertial.rotation * inertial.rotation.transpose();
    const Vector3 p = world_M_inertial.translation - r * inertial.translation;
    const Eigen::Quaterniond quat(r);
    q.head<3>() = p;
    q.segment<4>(3) << quat.x(), quat.y(), quat.z(), quat.w();
    const Vector3 wb = r.transpose() * fromBullet(mb.getBaseOmega());
    const Vector3 vb = r.transpose() * fromBullet(mb.getBaseVel()) - wb.cross(inertial.translation);
    v.head<3>() = vb;
    v.segment<3>(3) = wb;
  }
  for (int i = 0; i < model_.numBodies(); ++i) {
    if (body_link_[i] < 0) continue;
    const Body& b = model_.bodies[i];
    q[b.idx_q] = mb.getJointPos(body_link_[i]);
    v[b.idx_v] = mb.getJointVel(body_link_[i]);
  }
}

void BulletStateMapping::addGravity(btMultiBody& mb, const Vector3& gravity) const {
  const btVector3 g = toBullet(gravity);
  mb.addBaseForce(bullet_.masses[0] * g);
  for (int l = 0; l < mb.getNumLinks(); ++l) mb.addLinkForce(l, bullet_.masses[l + 1] * g);
}

void BulletStateMapping::addGeneralizedForces(btMultiBody& mb, const VectorX& q, const VectorX& tau) const {
  for (int i = 0; i < model_.numBodies(); ++i)
    if (body_link_[i] >= 0) mb.addJointTorque(body_link_[i], tau[model_.bodies[i].idx_v]);
  if (model_.base == BaseType::Floating) {
    // Base wrench at the base origin (base axes) -> force and moment at the
    // Bullet base frame origin, the root link's centre of mass (world axes).
    const Matrix3 r = basePose(model_, q).rotation;
    const Vector3 force = tau.head<3>();
    const Vector3 moment = tau.segment<3>(3) - bullet_.urdf_M_bullet[0].translation.cross(force);
    mb.addBaseForce(toBullet(r * force));
    mb.addBaseTorque(toBullet(r * moment));
  }
}

void BulletStateMapping::addActuatedTorques(btMultiBody& mb, const VectorX& tau_actuated) const {
  const int offset = model_.actuatedOffset();
  for (int i = 0; i < model_.numBodies(); ++i)
    if (body_link_[i] >= 0) mb.addJointTorque(body_link_[i], tau_actuated[model_.bodies[i].idx_v - offset]);
}

void BulletStateMapping::bulletToHierarchAcceleration(const VectorX& q, const VectorX& v, const VectorX& delta,
                                                      const btMultiBody& mb, VectorX& qdd) const {
  for (int i = 0; i < model_.numBodies(); ++i)
    if (body_link_[i] >= 0) qdd[model_.bodies[i].idx_v] = delta[6 + mb.getLink(body_link_[i]).m_dofOffset];
  if (model_.base == BaseType::Floating) {
    // Bullet: world angular acceleration and world acceleration of the root
    // CoM. Hierarch: derivative of the base twist in base axes.
    const Matrix3 r = basePose(model_, q).rotation;
    const Vector3 c = bullet_.urdf_M_bullet[0].translation;
    const Vector3 vb = v.head<3>(), wb = v.segment<3>(3);
    const Vector3 wb_dot = r.transpose() * delta.head<3>();
    const Vector3 vb_dot = r.transpose() * delta.segment<3>(3) - wb.cross(vb + wb.cross(c)) - wb_dot.cross(c);
    qdd.head<3>() = vb_dot;
    qdd.segment<3>(3) = wb_dot;
  }
}

int BulletStateMapping::linkOfUrdfLink(const std::string& urdf_link) const {
  if (urdf_link == bullet_.base_link) return -1;
  for (std::size_t l = 0; l < bullet_.link_names.size(); ++l)
    if (bullet_.link_names[l] == urdf_link) return static_cast<int>(l);
  return -2;
}

Transform BulletStateMapping::urdfLinkPose(const btMultiBody& mb, int bullet_link) const {
  const btTransform world_M_bullet =
      bullet_link < 0 ? mb.getBaseWorldTransform() : mb.getLink(bullet_link).m_cachedWorldTransform;
  return fromBullet(world_M_bullet) * bullet_.urdf_M_bullet[bullet_link + 1].inverse();
}

}  // namespace hierarch::sandbox
