#include "hierarch/model/data.hpp"

namespace hierarch {

Data::Data(const Model& model)
    : liMi(model.bodies.size()),
      oMi(model.bodies.size()),
      v(model.bodies.size(), Vector6::Zero()),
      a(model.bodies.size(), Vector6::Zero()),
      a_gf(model.bodies.size(), Vector6::Zero()),
      f(model.bodies.size(), Vector6::Zero()),
      composite_world(model.bodies.size()),
      articulated_inertia(model.bodies.size(), Matrix6::Zero()),
      articulated_bias(model.bodies.size(), Vector6::Zero()),
      velocity_product(model.bodies.size(), Vector6::Zero()),
      joint_force_map(model.bodies.size(), Vector6::Zero()),
      joint_pivot(VectorX::Zero(model.nv)),
      joint_bias(VectorX::Zero(model.nv)),
      oMf(model.frames.size()),
      J(Matrix6X::Zero(6, model.nv)),
      M(MatrixX::Zero(model.nv, model.nv)),
      M_ltl(MatrixX::Zero(model.nv, model.nv)),
      parent_dof(model.nv, -1),
      support_run_start(model.nv, 0),
      last_dof(model.bodies.size(), -1),
      tau(VectorX::Zero(model.nv)),
      nle(VectorX::Zero(model.nv)),
      g(VectorX::Zero(model.nv)),
      ddq(VectorX::Zero(model.nv)),
      rhs(VectorX::Zero(model.nv)),
      M_llt(model.nv),
      Jcom(Matrix3X::Zero(3, model.nv)),
      subtree_mass(model.bodies.size(), 0.0),
      subtree_com(model.bodies.size(), Vector3::Zero()),
      Ag(Matrix6X::Zero(6, model.nv)) {
  // Bodies are in topological order and their coordinates follow that order,
  // so every parent DoF precedes its child.
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    const int before = b.parent < 0 ? -1 : last_dof[b.parent];
    for (int k = 0; k < b.nv; ++k) parent_dof[b.idx_v + k] = k == 0 ? before : b.idx_v + k - 1;
    last_dof[i] = b.nv > 0 ? b.idx_v + b.nv - 1 : before;
  }
  for (int k = 0; k < model.nv; ++k)
    support_run_start[k] = k > 0 && parent_dof[k] == k - 1 ? support_run_start[k - 1] : k;
}

}  // namespace hierarch
