#pragma once
// Frame Jacobians and their drift J_dot(q, v) v.
#include "hierarch/model/kinematics.hpp"

namespace hierarch {

/// Body poses of q (data.liMi, data.oMi) and the world-frame motion subspace
/// of every joint (data.J), from which any frame Jacobian is read in
/// O(depth). The frame poses data.oMf are not updated (forwardKinematics
/// does that): a model may have many more frames than bodies (the iCub has
/// 213 links), and frameJacobian composes its own frame's pose.
void computeJointJacobians(const Model& model, Data& data, ConstVectorRef q);

/// J (6 x nv) of a frame, [linear; angular], such that frameVelocity == J v.
/// Requires computeJointJacobians (or crba, centroidalMomentumMatrix,
/// jacobianCenterOfMass) at the same q: reads data.oMi and data.J, not
/// data.oMf. Allocation-free.
void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame ref,
                   Eigen::Ref<Matrix6X> J);

/// d/dt (J(q) v) at constant v (zero acceleration): the term J_dot v of the
/// frame acceleration J qdd + J_dot v, in the same reference as the Jacobian.
/// Requires forwardKinematicsZeroAcceleration(q, v).
Vector6 frameAccelerationDrift(const Model& model, const Data& data, int frame,
                               ReferenceFrame ref);

}  // namespace hierarch
