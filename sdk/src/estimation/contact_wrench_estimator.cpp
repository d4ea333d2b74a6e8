#include "hierarch/estimation/contact_wrench_estimator.hpp"

#include "hierarch/model/model_error.hpp"
#include "../model/joint_motion.hpp"

namespace hierarch {
namespace {

/// Force transform X*_{a<-b} of the pose aMb: [n; tau]_a = X* [n; tau]_b.
Matrix6 forceTransform(const Transform& a_m_b) {
  Matrix6 x = Matrix6::Zero();
  x.topLeftCorner<3, 3>() = a_m_b.rotation;
  x.bottomRightCorner<3, 3>() = a_m_b.rotation;
  x.bottomLeftCorner<3, 3>() = skew(a_m_b.translation) * a_m_b.rotation;
  return x;
}

[[noreturn]] void badArgument(const std::string& what) {
  throw std::invalid_argument("ContactWrenchEstimator: " + what);
}

}  // namespace

int contactUnknowns(ContactType type) {
  switch (type) {
    case ContactType::Wrench: return 6;
    case ContactType::Force: return 3;
    case ContactType::NormalForce: return 1;
  }
  return 0;
}

ContactWrenchEstimator::ContactWrenchEstimator(const Model& model,
                                               const std::vector<std::string>& sensor_joints,
                                               const std::vector<ContactSpec>& contacts)
    : model_(model),
      data_(model),
      sub_trees_(model, sensor_joints),
      solves_(sub_trees_.subTrees().size()),
      body_force_(model.bodies.size(), Vector6::Zero()),
      joint_force_(model.bodies.size(), Vector6::Zero()),
      tau_(VectorX::Zero(model.nv)) {
  int offset = 0;
  for (const ContactSpec& spec : contacts) {
    Contact c;
    c.frame = model.frameIndex(spec.frame);  // ModelError naming the frame
    c.body = model.frames[c.frame].body;
    c.sub_tree = sub_trees_.subTreeOfBody(c.body);
    c.type = spec.type;
    c.size = contactUnknowns(spec.type);
    c.offset = offset;
    offset += c.size;
    if (spec.type == ContactType::NormalForce) {
      if (!spec.normal.allFinite() || spec.normal.norm() < 1e-12)
        badArgument("contact at frame '" + spec.frame + "': normal is not a direction");
      c.normal = spec.normal.normalized();
    }
    if (model.base == BaseType::Fixed && c.sub_tree == 0)
      badArgument("contact at frame '" + spec.frame +
                  "' is on the root sub-tree of a fixed-base model, whose balance also holds "
                  "the unknown reaction of the world; put a sensor between it and the root");
    solves_[c.sub_tree].contacts.push_back(static_cast<int>(contacts_.size()));
    contacts_.push_back(c);
  }
  unknowns_ = VectorX::Zero(offset);
  for (Solve& s : solves_) {
    int n = 0;
    for (int k : s.contacts) n += contacts_[k].size;
    s.a = Matrix6X::Zero(6, n);
    s.x = VectorX::Zero(n);
  }
}

void ContactWrenchEstimator::estimate(ConstVectorRef q, ConstVectorRef v, ConstVectorRef qdd,
                                      const Eigen::Ref<const Matrix6X>& sensor_wrenches) {
  if (q.size() != model_.nq)
    badArgument("q has size " + std::to_string(q.size()) + ", model '" + model_.name +
                "' has nq = " + std::to_string(model_.nq));
  if (v.size() != model_.nv)
    badArgument("v has size " + std::to_string(v.size()) + ", expected nv = " +
                std::to_string(model_.nv));
  if (qdd.size() != model_.nv)
    badArgument("qdd has size " + std::to_string(qdd.size()) + ", expected nv = " +
                std::to_string(model_.nv));
  if (sensor_wrenches.cols() != sub_trees_.numSensors())
    badArgument("sensor_wrenches has " + std::to_string(sensor_wrenches.cols()) +
                " columns, one per sensor expected (" + std::to_string(sub_trees_.numSensors()) +
                ")");

  forwardKinematics(model_, data_, q, v, qdd);
  Vector6 gravity_up = Vector6::Zero();
  gravity_up.head<3>() = -model_.gravity;
  for (int i = 0; i < model_.numBodies(); ++i) {
    const SpatialInertia& inertia = model_.bodies[i].inertia;
    const Vector6 a = data_.a[i] + data_.oMi[i].actInvMotion(gravity_up);
    body_force_[i] = inertia * a + crossForce(data_.v[i], inertia * data_.v[i]);
  }

  // Balance of each sub-tree, at its root frame.
  const std::vector<SubTree>& trees = sub_trees_.subTrees();
  const std::vector<FtSensor>& sensors = sub_trees_.sensors();
  for (std::size_t s = 0; s < trees.size(); ++s) {
    const SubTree& tree = trees[s];
    Solve& solve = solves_[s];
    const Transform& o_m_r = data_.oMi[tree.root];
    Vector6 world = Vector6::Zero();
    for (int i : tree.bodies) world += data_.oMi[i].actForce(body_force_[i]);
    for (int k : tree.leaf_sensors)
      world += data_.oMi[sensors[k].body].actForce(sensor_wrenches.col(k));
    solve.b = o_m_r.actInvForce(world);
    if (tree.root_sensor >= 0) solve.b -= sensor_wrenches.col(tree.root_sensor);

    int col = 0;
    const Transform r_m_o = o_m_r.inverse();
    for (int k : solve.contacts) {
      const Contact& c = contacts_[k];
      const Matrix6 x = forceTransform(r_m_o * data_.oMf[c.frame]);
      switch (c.type) {
        case ContactType::Wrench: solve.a.middleCols<6>(col) = x; break;
        case ContactType::Force: solve.a.middleCols<3>(col) = x.leftCols<3>(); break;
        case ContactType::NormalForce:
          solve.a.col(col) = x.leftCols<3>() * c.normal;
          break;
      }
      col += c.size;
    }

    // x = A^+ b = A^T (A A^T)^+ b: the minimum-norm least-squares solution.
    if (solve.a.cols() == 0) {
      solve.rank = 0;
      solve.residual = solve.b.norm();
      continue;
    }
    const Matrix6 gram = solve.a.lazyProduct(solve.a.transpose());
    eig_.compute(gram);
    const Vector6& lambda = eig_.eigenvalues();
    const double tol = 1e-12 * std::max(lambda.cwiseAbs().maxCoeff(), 1e-300);
    const Matrix6& u = eig_.eigenvectors();
    Vector6 y = u.transpose() * solve.b;
    solve.rank = 0;
    for (int j = 0; j < 6; ++j) {
      if (lambda[j] > tol) {
        y[j] /= lambda[j];
        ++solve.rank;
      } else {
        y[j] = 0.0;
      }
    }
    const Vector6 z = u * y;
    solve.x.noalias() = solve.a.transpose().lazyProduct(z);
    solve.residual = (solve.a.lazyProduct(solve.x) - solve.b).norm();

    col = 0;
    for (int k : solve.contacts) {
      Contact& c = contacts_[k];
      unknowns_.segment(c.offset, c.size) = solve.x.segment(col, c.size);
      c.wrench.setZero();
      switch (c.type) {
        case ContactType::Wrench: c.wrench = solve.x.segment<6>(col); break;
        case ContactType::Force: c.wrench.head<3>() = solve.x.segment<3>(col); break;
        case ContactType::NormalForce: c.wrench.head<3>() = solve.x[col] * c.normal; break;
      }
      col += c.size;
    }
  }

  // Joint torques: backward Newton-Euler pass with the estimated contacts;
  // a sensor body hands its measured wrench to its parent.
  for (int i = 0; i < model_.numBodies(); ++i) joint_force_[i] = body_force_[i];
  for (const Contact& c : contacts_)
    joint_force_[c.body] -= model_.frames[c.frame].placement.actForce(c.wrench);
  for (int i = model_.numBodies() - 1; i >= 0; --i) {
    const Body& b = model_.bodies[i];
    const int sensor = sub_trees_.sensorOfBody(i);
    for (int k = 0; k < b.nv; ++k)
      tau_[b.idx_v + k] = detail::projectOnMotionSubspace(b, k, joint_force_[i]);
    if (b.parent < 0) continue;
    if (sensor >= 0)
      joint_force_[b.parent] += data_.liMi[i].actForce(sensor_wrenches.col(sensor));
    else
      joint_force_[b.parent] += data_.liMi[i].actForce(joint_force_[i]);
  }
}

}  // namespace hierarch
