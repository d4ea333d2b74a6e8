#include "hierarch/model/rnea.hpp"

#include "joint_motion.hpp"

namespace hierarch {
namespace {

/// Newton-Euler recursion. Velocity and acceleration are taken as zero when
/// their flag is off (their argument is then not read).
void newtonEuler(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, bool with_v,
                 ConstVectorRef a, bool with_a, Eigen::Ref<VectorX> out) {
  Vector6 world_acc = Vector6::Zero();
  world_acc.head<3>() = -model.gravity;  // gravity as an upward acceleration of the world
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    data.liMi[i] = detail::jointPlacement(b, q);
    const Vector6 vj = with_v ? detail::jointMotion(b, v) : Vector6::Zero();
    const Vector6 aj = with_a ? detail::jointMotion(b, a) : Vector6::Zero();
    if (b.parent >= 0) {
      data.v[i] = data.liMi[i].actInvMotion(data.v[b.parent]) + vj;
      data.a_gf[i] =
          data.liMi[i].actInvMotion(data.a_gf[b.parent]) + aj + crossMotion(data.v[i], vj);
    } else {
      data.v[i] = vj;
      data.a_gf[i] = data.liMi[i].actInvMotion(world_acc) + aj;
    }
    const SpatialInertia& inertia = b.inertia;
    data.f[i] = inertia * data.a_gf[i] + crossForce(data.v[i], inertia * data.v[i]);
  }
  for (int i = model.numBodies() - 1; i >= 0; --i) {
    const Body& b = model.bodies[i];
    for (int k = 0; k < b.nv; ++k) out[b.idx_v + k] = detail::projectOnMotionSubspace(b, k, data.f[i]);
    if (b.parent >= 0) data.f[b.parent] += data.liMi[i].actForce(data.f[i]);
  }
}

}  // namespace

const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                    ConstVectorRef a) {
  newtonEuler(model, data, q, v, true, a, true, data.tau);
  return data.tau;
}

const VectorX& nonLinearEffects(const Model& model, Data& data, ConstVectorRef q,
                                ConstVectorRef v) {
  newtonEuler(model, data, q, v, true, v, false, data.nle);
  return data.nle;
}

const VectorX& generalizedGravity(const Model& model, Data& data, ConstVectorRef q) {
  newtonEuler(model, data, q, q, false, q, false, data.g);
  return data.g;
}

}  // namespace hierarch
