#include "hierarch/model/centroidal.hpp"

#include "composite_inertia.hpp"

namespace hierarch {
namespace {

/// A force vector at the world origin moved to the point c (world axes).
Vector6 shiftForceTo(const Vector6& f_origin, const Vector3& c) {
  Vector6 out;
  out.head<3>() = f_origin.head<3>();
  out.tail<3>() = f_origin.tail<3>() - c.cross(f_origin.head<3>());
  return out;
}

Vector3 worldCenterOfMass(const Model& model, const Data& data) {
  Vector3 sum = Vector3::Zero();
  double total = 0.0;
  for (int i = 0; i < model.numBodies(); ++i) {
    const SpatialInertia& inertia = model.bodies[i].inertia;
    sum += inertia.mass * data.oMi[i].actPoint(inertia.com);
    total += inertia.mass;
  }
  return total > 0.0 ? Vector3(sum / total) : Vector3::Zero();
}

}  // namespace

const Matrix6X& centroidalMomentumMatrix(const Model& model, Data& data, ConstVectorRef q) {
  // The composite-inertia pass of the CRBA without the joint-space part:
  // body poses, world motion subspaces and subtree inertias at the origin.
  detail::updateWorldCompositeInertias(model, data, q);
  data.com = data.composite_world[0].com();
  // Column k of A at the world origin is the momentum of the subtree that joint
  // coordinate k moves rigidly: composite inertia times the joint's motion.
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    for (int col = b.idx_v; col < b.idx_v + b.nv; ++col)
      data.Ag.col(col) = shiftForceTo(data.composite_world[i] * data.J.col(col), data.com);
  }
  return data.Ag;
}

Vector6 centroidalMomentum(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  forwardKinematics(model, data, q, v);
  Vector6 h = Vector6::Zero();
  for (int i = 0; i < model.numBodies(); ++i)
    h += data.oMi[i].actForce(model.bodies[i].inertia * data.v[i]);
  return shiftForceTo(h, worldCenterOfMass(model, data));
}

Vector6 centroidalMomentumDrift(const Model& model, Data& data, ConstVectorRef q,
                                ConstVectorRef v) {
  forwardKinematicsZeroAcceleration(model, data, q, v);
  // Rate of momentum about the fixed world origin, then about the CoM: since
  // the CoM velocity is parallel to the linear momentum, d/dt k_G = k_O_dot - c x l_dot.
  Vector6 rate = Vector6::Zero();
  for (int i = 0; i < model.numBodies(); ++i) {
    const SpatialInertia& inertia = model.bodies[i].inertia;
    const Vector6 body_rate = inertia * data.a[i] + crossForce(data.v[i], inertia * data.v[i]);
    rate += data.oMi[i].actForce(body_rate);
  }
  return shiftForceTo(rate, worldCenterOfMass(model, data));
}

}  // namespace hierarch
