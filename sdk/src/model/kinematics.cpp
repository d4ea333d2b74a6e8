#include "hierarch/model/kinematics.hpp"

#include "body_placements.hpp"

namespace hierarch {
namespace {

void updatePlacements(const Model& model, Data& data, ConstVectorRef q) {
  detail::updateBodyPlacements(model, data, q);
  detail::updateFramePlacements(model, data);
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q) {
  updatePlacements(model, data, q);
}

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  updatePlacements(model, data, q);
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    data.v[i] = detail::jointMotion(b, v);
    if (b.parent >= 0) data.v[i] += data.liMi[i].actInvMotion(data.v[b.parent]);
  }
}

namespace {

void propagateMotion(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                     ConstVectorRef a, bool with_a) {
  updatePlacements(model, data, q);
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    const Vector6 vj = detail::jointMotion(b, v);
    data.v[i] = vj;
    data.a[i] = with_a ? detail::jointMotion(b, a) : Vector6::Zero();
    if (b.parent >= 0) {
      data.v[i] += data.liMi[i].actInvMotion(data.v[b.parent]);
      data.a[i] += data.liMi[i].actInvMotion(data.a[b.parent]);
    }
    data.a[i] += crossMotion(data.v[i], vj);
  }
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                       ConstVectorRef a) {
  propagateMotion(model, data, q, v, a, true);
}

void forwardKinematicsZeroAcceleration(const Model& model, Data& data, ConstVectorRef q,
                                       ConstVectorRef v) {
  propagateMotion(model, data, q, v, v, false);
}

Vector6 frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame ref) {
  const Frame& fr = model.frames[frame];
  const Vector6 local = fr.placement.actInvMotion(data.v[fr.body]);
  if (ref == ReferenceFrame::Local) return local;
  const Matrix3& r = data.oMf[frame].rotation;
  Vector6 out;
  out.head<3>() = r * local.head<3>();
  out.tail<3>() = r * local.tail<3>();
  return out;
}

}  // namespace hierarch
