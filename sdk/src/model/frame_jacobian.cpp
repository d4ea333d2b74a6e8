#include "hierarch/model/frame_jacobian.hpp"

#include "body_placements.hpp"

namespace hierarch {

void computeJointJacobians(const Model& model, Data& data, ConstVectorRef q) {
  detail::updateBodiesAndMotionSubspaces(model, data, q);
}

void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame ref,
                   Eigen::Ref<Matrix6X> J) {
  J.setZero();
  // The frame's pose from its body's, one composition (data.oMf is not read:
  // computeJointJacobians does not update the frames).
  const Frame& fr = model.frames[frame];
  const Transform& oMi = data.oMi[fr.body];
  const Vector3 p = oMi.actPoint(fr.placement.translation);
  const bool local = ref == ReferenceFrame::Local;
  const Matrix3 rt = local ? Matrix3((oMi.rotation * fr.placement.rotation).transpose()) : Matrix3();
  // The coordinates that move the frame: its body's and their ancestors'.
  for (int col = data.last_dof[fr.body]; col >= 0; col = data.parent_dof[col]) {
    const Vector3 w = data.J.col(col).tail<3>();
    const Vector3 v = data.J.col(col).head<3>() + w.cross(p);  // velocity of the frame origin
    if (local) {
      J.col(col).head<3>().noalias() = rt * v;
      J.col(col).tail<3>().noalias() = rt * w;
    } else {
      J.col(col).head<3>() = v;
      J.col(col).tail<3>() = w;
    }
  }
}

Vector6 frameAccelerationDrift(const Model& model, const Data& data, int frame,
                               ReferenceFrame ref) {
  const Frame& fr = model.frames[frame];
  // In a body-fixed frame the spatial acceleration is the time derivative of
  // the local velocity components, which is what J_local_dot v is.
  const Vector6 a = fr.placement.actInvMotion(data.a[fr.body]);
  if (ref == ReferenceFrame::Local) return a;
  const Vector6 v = fr.placement.actInvMotion(data.v[fr.body]);
  const Matrix3& r = data.oMf[frame].rotation;
  Vector6 out;
  out.head<3>() = r * (a.head<3>() + v.tail<3>().cross(v.head<3>()));
  out.tail<3>() = r * a.tail<3>();
  return out;
}

}  // namespace hierarch
