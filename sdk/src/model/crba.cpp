#include "hierarch/model/crba.hpp"

#include "composite_inertia.hpp"

namespace hierarch {
namespace {

/// The CRBA in the world frame: column k of M is the momentum F = Yc_i S_k of
/// the subtree that coordinate k moves (Yc_i the composite inertia of its
/// body i, S_k its world motion subspace), read by every coordinate r that
/// supports it: M(r, k) = S_r . F. The supports are walked through
/// data.parent_dof (by runs, data.support_run_start), so r <= k: the upper triangle; the lower one too when
/// kBothTriangles. (Within the free flyer, parent_dof chains its six
/// coordinates, so its diagonal block is covered as well.)
template <bool kBothTriangles>
void compositeRigidBody(const Model& model, Data& data, ConstVectorRef q) {
  detail::updateWorldCompositeInertias(model, data, q);
  if (kBothTriangles)
    data.M.setZero();
  else
    data.M.triangularView<Eigen::Upper>().setZero();
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    for (int k = b.idx_v; k < b.idx_v + b.nv; ++k) {
      const Vector6 force = data.composite_world[i] * data.J.col(k);
      // The supports of k as runs of consecutive coordinates [start, r].
      for (int r = k; r >= 0; r = data.parent_dof[data.support_run_start[r]]) {
        for (int j = data.support_run_start[r]; j <= r; ++j) {
          const double m = data.J.col(j).dot(force);
          data.M(j, k) = m;
          if (kBothTriangles) data.M(k, j) = m;
        }
      }
    }
  }
}

}  // namespace

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
  compositeRigidBody<true>(model, data, q);
  return data.M;
}

const MatrixX& crbaUpperTriangle(const Model& model, Data& data, ConstVectorRef q) {
  compositeRigidBody<false>(model, data, q);
  return data.M;
}

}  // namespace hierarch
