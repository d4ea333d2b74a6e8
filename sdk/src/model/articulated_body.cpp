#include "hierarch/model/articulated_body.hpp"

#include <Eigen/Cholesky>

#include "joint_motion.hpp"

namespace hierarch {
namespace {

/// X I X^T: a body-frame 6x6 inertia of a child expressed in its parent's frame,
/// liMi = (R, p), X = [R 0; P R R] with P = [p]x (forces from child to parent).
/// By blocks, with I = [A B; B^T C] and A' = R A R^T, B' = R B R^T, C' = R C R^T:
/// X I X^T = [A', T; T^T, C' + P T + (P B')^T] where T = B' - A' P.
Matrix6 inertiaInParent(const Transform& li_m_i, const Matrix6& inertia) {
  const Matrix3& r = li_m_i.rotation;
  const Matrix3 a = r * inertia.topLeftCorner<3, 3>() * r.transpose();
  const Matrix3 b = r * inertia.topRightCorner<3, 3>() * r.transpose();
  const Matrix3 c = r * inertia.bottomRightCorner<3, 3>() * r.transpose();
  const Matrix3 p = skew(li_m_i.translation);
  const Matrix3 t = b - a * p;
  Matrix6 out;
  out.topLeftCorner<3, 3>() = a;
  out.topRightCorner<3, 3>() = t;
  out.bottomLeftCorner<3, 3>() = t.transpose();
  out.bottomRightCorner<3, 3>() = c + p * t + (p * b).transpose();
  return out;
}

/// Pass 1, root to leaves: velocities, velocity-product accelerations, and
/// each body's own inertia and bias force to start the articulated ones.
void propagateVelocities(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    data.liMi[i] = detail::jointPlacement(b, q);
    const Vector6 vj = detail::jointMotion(b, v);
    if (b.parent >= 0) {
      data.v[i] = data.liMi[i].actInvMotion(data.v[b.parent]) + vj;
      data.velocity_product[i] = crossMotion(data.v[i], vj);
    } else {
      data.v[i] = vj;
      data.velocity_product[i].setZero();
    }
    data.articulated_inertia[i] = b.inertia.matrix();
    data.articulated_bias[i] = crossForce(data.v[i], b.inertia * data.v[i]);
  }
}

/// Pass 2, leaves to root: the articulated inertia and bias force of each
/// body, handed to its parent through the joint. False on a zero pivot.
bool accumulateArticulatedInertias(const Model& model, Data& data, ConstVectorRef tau) {
  for (int i = model.numBodies() - 1; i >= 0; --i) {
    const Body& b = model.bodies[i];
    const Matrix6& ia = data.articulated_inertia[i];
    const Vector6& pa = data.articulated_bias[i];
    Matrix6 ia_passed;
    Vector6 pa_passed;
    if (b.nv == 1) {
      const Vector6 s = detail::motionSubspaceColumn(b, 0);
      const Vector6 u_map = ia * s;
      const double d = s.dot(u_map);
      if (!(d > 0.0)) return false;
      const double u = tau[b.idx_v] - s.dot(pa);
      data.joint_force_map[i] = u_map;
      data.joint_pivot[b.idx_v] = d;
      data.joint_bias[b.idx_v] = u;
      if (b.parent < 0) continue;
      ia_passed = ia;
      ia_passed.noalias() -= (u_map / d) * u_map.transpose();
      pa_passed = pa + ia_passed * data.velocity_product[i] + u_map * (u / d);
    } else if (b.nv == 6) {  // free flyer: S = I, the joint passes no inertia
      data.joint_bias.segment<6>(b.idx_v) = tau.segment<6>(b.idx_v) - pa;
      if (b.parent < 0) continue;
      ia_passed.setZero();
      pa_passed = pa + data.joint_bias.segment<6>(b.idx_v);
    } else {  // no DoF: the body is rigidly part of its parent
      if (b.parent < 0) continue;
      ia_passed = ia;
      pa_passed = pa + ia * data.velocity_product[i];
    }
    data.articulated_inertia[b.parent] += inertiaInParent(data.liMi[i], ia_passed);
    data.articulated_bias[b.parent] += data.liMi[i].actForce(pa_passed);
  }
  return true;
}

/// Pass 3, root to leaves: accelerations (gravity as a base acceleration) and qdd.
bool propagateAccelerations(const Model& model, Data& data) {
  Vector6 world_acc = Vector6::Zero();
  world_acc.head<3>() = -model.gravity;
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    Vector6 a = b.parent >= 0 ? Vector6(data.liMi[i].actInvMotion(data.a_gf[b.parent]) + data.velocity_product[i])
                              : data.liMi[i].actInvMotion(world_acc);
    if (b.nv == 1) {
      const double qdd =
          (data.joint_bias[b.idx_v] - data.joint_force_map[i].dot(a)) / data.joint_pivot[b.idx_v];
      data.ddq[b.idx_v] = qdd;
      a += detail::motionSubspaceColumn(b, 0) * qdd;
    } else if (b.nv == 6) {
      const Eigen::LLT<Matrix6> llt(data.articulated_inertia[i]);
      if (llt.info() != Eigen::Success) return false;
      const Vector6 qdd = llt.solve(Vector6(data.joint_bias.segment<6>(b.idx_v) - data.articulated_inertia[i] * a));
      data.ddq.segment<6>(b.idx_v) = qdd;
      a += qdd;
    }
    data.a_gf[i] = a;
  }
  return true;
}

}  // namespace

bool articulatedBodyForwardDynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                    ConstVectorRef tau) {
  propagateVelocities(model, data, q, v);
  if (!accumulateArticulatedInertias(model, data, tau) || !propagateAccelerations(model, data)) {
    data.ddq.setZero();
    return false;
  }
  return true;
}

}  // namespace hierarch
