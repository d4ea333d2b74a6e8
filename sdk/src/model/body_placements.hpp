#pragma once
// Internal: body poses (liMi, oMi, no frames) and the world-frame motion
// subspaces data.J, shared by the algorithms that need only bodies (CRBA, A_G,
// computeJointJacobians), and the frame poses for forward kinematics.
#include "joint_motion.hpp"

namespace hierarch::detail {

/// liMi and oMi of body i, its parent's oMi being up to date.
[[gnu::always_inline]] inline void placeBody(const Model& model, Data& data, ConstVectorRef q, int i) {
  const Body& b = model.bodies[i];
  data.liMi[i] = jointPlacement(b, q);
  if (b.parent < 0)
    data.oMi[i] = data.liMi[i];
  else
    data.oMi[i] = data.oMi[b.parent] * data.liMi[i];
}

inline void updateBodyPlacements(const Model& model, Data& data, ConstVectorRef q) {
  for (int i = 0; i < model.numBodies(); ++i) placeBody(model, data, q, i);
}

/// data.oMf from the body poses in data.oMi: one composition per frame.
inline void updateFramePlacements(const Model& model, Data& data) {
  for (int k = 0; k < model.numFrames(); ++k) {
    const Frame& fr = model.frames[k];
    data.oMf[k] = data.oMi[fr.body] * fr.placement;
  }
}

/// The columns of data.J of body i from its pose data.oMi[i]: column k is
/// oMi.actMotion(S_k), written for each joint type without the zeros of S.
[[gnu::always_inline]] inline void updateWorldMotionSubspace(const Model& model, Data& data, int i) {
  const Body& b = model.bodies[i];
  const Transform& x = data.oMi[i];
  switch (b.joint) {
    case JointType::Revolute: {
      const Vector3 w = x.rotation * b.axis;
      data.J.col(b.idx_v).head<3>() = x.translation.cross(w);
      data.J.col(b.idx_v).tail<3>() = w;
      break;
    }
    case JointType::Prismatic:
      data.J.col(b.idx_v).head<3>() = x.rotation * b.axis;
      data.J.col(b.idx_v).tail<3>().setZero();
      break;
    default:
      for (int k = 0; k < b.nv; ++k) data.J.col(b.idx_v + k) = x.actMotion(motionSubspaceColumn(b, k));
  }
}

/// Body poses (liMi, oMi) and the world motion subspaces (data.J) of q, in two
/// passes (fusing them measured slower): what computeJointJacobians, the CRBA
/// and A_G start from.
inline void updateBodiesAndMotionSubspaces(const Model& model, Data& data, ConstVectorRef q) {
  updateBodyPlacements(model, data, q);
  for (int i = 0; i < model.numBodies(); ++i) updateWorldMotionSubspace(model, data, i);
}

}  // namespace hierarch::detail
