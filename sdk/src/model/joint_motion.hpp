#pragma once
// Internal: how each joint type moves its body. S is the motion subspace in
// the body frame: revolute [0; axis], prismatic [axis; 0], free flyer I6.
#include <Eigen/Geometry>
#include <cmath>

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

/// base * Rot(axis, angle). About a coordinate axis +-e_a, the usual URDF
/// case, only two columns of base turn: col_i = c b_i + s b_j, col_j = -s b_i
/// + c b_j with (a, i, j) cyclic; any other axis takes the full product.
[[gnu::always_inline]] inline Matrix3 rotatedAboutAxis(const Matrix3& base, const Vector3& axis, double angle) {
  int a = -1;
  if (axis.y() == 0.0 && axis.z() == 0.0)
    a = 0;
  else if (axis.x() == 0.0 && axis.z() == 0.0)
    a = 1;
  else if (axis.x() == 0.0 && axis.y() == 0.0)
    a = 2;
  if (a < 0) return base * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  const double signed_angle = axis[a] > 0.0 ? angle : -angle;
  const double c = std::cos(signed_angle);
  const double s = std::sin(signed_angle);
  const int i = (a + 1) % 3;
  const int j = (a + 2) % 3;
  Matrix3 out;
  out.col(a) = base.col(a);
  out.col(i) = c * base.col(i) + s * base.col(j);
  out.col(j) = c * base.col(j) - s * base.col(i);
  return out;
}

/// liMi = placement * jointTransform, composed for each joint type without
/// multiplying by the identity parts of the joint transform.
[[gnu::always_inline]] inline Transform jointPlacement(const Body& body, ConstVectorRef q) {
  switch (body.joint) {
    case JointType::Revolute:
      return Transform(rotatedAboutAxis(body.placement.rotation, body.axis, q[body.idx_q]),
                       body.placement.translation);
    case JointType::Prismatic:
      return Transform(body.placement.rotation,
                       body.placement.translation + body.placement.rotation * (body.axis * q[body.idx_q]));
    case JointType::Root:
    case JointType::Fixed:
      return body.placement;
    case JointType::FreeFlyer:
    default:
      return body.placement * jointTransform(body, q);
  }
}

}  // namespace hierarch::detail
