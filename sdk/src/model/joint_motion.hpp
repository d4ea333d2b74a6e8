#pragma once
// Internal: how each joint type moves its body. S is the motion subspace in
// the body frame: revolute [0; axis], prismatic [axis; 0], free flyer I6.
#include <Eigen/Geometry>

#include "hierarch/model/kinematics.hpp"

namespace hierarch::detail {

inline Transform jointTransform(const Body& body, ConstVectorRef q) {
  switch (body.joint) {
    case JointType::Revolute:
      return Transform(Eigen::AngleAxisd(q[body.idx_q], body.axis).toRotationMatrix(),
                       Vector3::Zero());
    case JointType::Prismatic:
      return Transform(Matrix3::Identity(), body.axis * q[body.idx_q]);
    case JointType::FreeFlyer: {
      const Eigen::Quaterniond quat(q[body.idx_q + 6], q[body.idx_q + 3], q[body.idx_q + 4],
                                    q[body.idx_q + 5]);
      return Transform(quat.normalized().toRotationMatrix(), q.segment<3>(body.idx_q));
    }
    case JointType::Root:
    case JointType::Fixed:
    default:
      return Transform::Identity();
  }
}

/// S * x for the joint's coordinates x (a slice of v or of an acceleration).
inline Vector6 jointMotion(const Body& body, ConstVectorRef x) {
  Vector6 m = Vector6::Zero();
  switch (body.joint) {
    case JointType::Revolute:
      m.tail<3>() = body.axis * x[body.idx_v];
      break;
    case JointType::Prismatic:
      m.head<3>() = body.axis * x[body.idx_v];
      break;
    case JointType::FreeFlyer:
      m = x.segment<6>(body.idx_v);
      break;
    case JointType::Root:
    case JointType::Fixed:
      break;
  }
  return m;
}

/// Column k of S.
inline Vector6 motionSubspaceColumn(const Body& body, int k) {
  Vector6 m = Vector6::Zero();
  switch (body.joint) {
    case JointType::Revolute:
      m.tail<3>() = body.axis;
      break;
    case JointType::Prismatic:
      m.head<3>() = body.axis;
      break;
    case JointType::FreeFlyer:
      m[k] = 1.0;
      break;
    case JointType::Root:
    case JointType::Fixed:
      break;
  }
  return m;
}

/// S_k^T f: the generalised force of joint coordinate k under the body force f.
inline double projectOnMotionSubspace(const Body& body, int k, const Vector6& force) {
  switch (body.joint) {
    case JointType::Revolute:
      return body.axis.dot(force.tail<3>());
    case JointType::Prismatic:
      return body.axis.dot(force.head<3>());
    case JointType::FreeFlyer:
      return force[k];
    case JointType::Root:
    case JointType::Fixed:
    default:
      return 0.0;
  }
}

/// liMi of every body (poses relative to the parent), all that CRBA and RNEA
/// need: cheaper than forward kinematics, which also makes world poses.
inline void updateJointPlacements(const Model& model, Data& data, ConstVectorRef q) {
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    data.liMi[i] = b.placement * jointTransform(b, q);
  }
}

}  // namespace hierarch::detail
