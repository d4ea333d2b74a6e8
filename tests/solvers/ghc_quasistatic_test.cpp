// The `ghc-quasistatic` solver (Jacobian-transpose GHC) on random problems
// (fixed seeds, 50 per model): the root's static equilibrium on the floating
// humanoid with two planar foot contacts, torque bounds, the sign of the
// mapping tau = g + sum P_k J_k^T w_k on the fixed-base KUKA, and strictness:
// the top task's wrench does not depend on a lower task.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

constexpr int kProblems = 50;

std::unique_ptr<Controller> build(const std::string& yaml) {
  return Controller::fromConfig(ConfigNode::loadString(yaml, "test.yaml"));
}

std::string kuka(const std::string& tasks, const std::string& levels, const std::string& constraints) {
  return "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\ntasks:\n" + tasks +
         "constraints:\n  - {name: dynamics, type: equation-of-motion}\n" + constraints +
         "levels: " + levels + "\nsolver: {type: ghc-quasistatic, ghc-quasistatic: {regularization: 1.0e-8}}\n";
}

RobotState randomState(const Controller& c, std::mt19937& gen, int first_joint, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s = c.initialState();
  for (int k = first_joint; k < c.model().nq; ++k) s.q[k] = spread * u(gen);
  for (int k = 0; k < c.model().nv; ++k) s.v[k] = 0.2 * u(gen);
  return s;
}

VectorX randomPosture(int n, std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorX p(n);
  for (int k = 0; k < n; ++k) p[k] = u(gen);
  return p;
}

// The desired wrench of a task, w* = Kp e - Kd J v (selected axes).
VectorX desiredWrench(const MotionTask& t, const VectorX& v) {
  const VectorX jv = t.jacobian() * v;
  VectorX w(t.dimension());
  for (int r = 0; r < t.dimension(); ++r) {
    const int a = t.selectedAxes()[r];
    w[r] = t.kp()[a] * t.error()[r] - t.kd()[a] * jv[a];
  }
  return w;
}

TEST(GhcQuasiStatic, KukaTorqueIsGravityPlusJacobianTransposeWrench) {
  auto c = build(kuka("  - {name: ee, type: cartesian, frame: lwr_ee, kp: 40, kd: 10}\n", "[[ee]]", ""));
  std::mt19937 gen(11);
  Data d(c->model());
  for (int s = 0; s < kProblems; ++s) {
    const RobotState state = randomState(*c, gen, 0, 0.8);
    VectorX target = Vector3(0.4, 0.1, 0.5) + 0.2 * Vector3::Random();
    ASSERT_TRUE(c->task("ee").setTarget(target));
    const Command& cmd = c->update(state, 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    const auto& t = dynamic_cast<const MotionTask&>(c->task("ee"));
    const VectorX g = generalizedGravity(c->model(), d, state.q);
    const VectorX expected = g + t.jacobian().transpose() * desiredWrench(t, state.v) / (1.0 + 1e-8);
    EXPECT_LT((cmd.tau - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff())) << s;
    // qdd is the forward dynamics of the command.
    computeControlQuantities(c->model(), d, state);
    const VectorX lhs = d.M * cmd.qdd + d.nle;
    EXPECT_LT((lhs - cmd.tau).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + cmd.tau.cwiseAbs().maxCoeff())) << s;
  }
}

TEST(GhcQuasiStatic, ForceTaskPushesWithItsReferencePlusFeedback) {
  // tau = g + J_n^T w, w = (F_ref + force_kp (F_ref - F)) / (1 + regularization), J_n = n^T J_lin.
  auto c = build(kuka("  - {name: push, type: force, frame: lwr_ee, direction: [0, 0, -1], target: 25, force_kp: 0.5}\n",
                      "[[push]]", ""));
  std::mt19937 gen(12);
  Data d(c->model());
  for (int s = 0; s < kProblems; ++s) {
    const RobotState state = randomState(*c, gen, 0, 0.8);
    const double measured = 40.0 * (s % 5) / 4.0;
    ASSERT_TRUE(c->task("push").setMeasurement(VectorX::Constant(1, measured)));
    const Command& cmd = c->update(state, 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    const auto& t = dynamic_cast<const MotionTask&>(c->task("push"));
    const VectorX g = generalizedGravity(c->model(), d, state.q);
    const double w = (25.0 + 0.5 * (25.0 - measured)) / (1.0 + 1e-8);
    const VectorX expected = g + t.jacobian().row(0).transpose() * w;
    EXPECT_LT((cmd.tau - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff())) << s;
    EXPECT_NEAR(cmd.tasks[0].error, std::abs(25.0 - measured), 1e-12);
  }
}

TEST(GhcQuasiStatic, KukaTopWrenchIgnoresLowerTasksAndTorqueBoundsHold) {
  const std::string tasks =
      "  - {name: ee, type: cartesian, frame: lwr_ee, kp: 40, kd: 10}\n"
      "  - {name: elbow, type: cartesian, frame: lwr_elbow, kp: 40, kd: 10}\n"
      "  - {name: posture, type: posture, kp: 20, kd: 5}\n";
  auto full = build(kuka(tasks, "[[ee], [elbow], [posture]]", ""));
  auto top = build(kuka("  - {name: ee, type: cartesian, frame: lwr_ee, kp: 40, kd: 10}\n", "[[ee]]", ""));
  auto bounded = build(kuka(tasks, "[[ee], [elbow], [posture]]", "  - {name: torques, type: torque-limits, limit: 15}\n"));
  std::mt19937 gen(12);
  Data d(full->model());
  int active = 0;
  for (int s = 0; s < kProblems; ++s) {
    const RobotState state = randomState(*full, gen, 0, 0.8);
    const VectorX target = Vector3(0.4, 0.1, 0.5) + 0.3 * Vector3::Random();
    const VectorX posture = randomPosture(7, gen);
    for (Controller* c : {full.get(), top.get(), bounded.get()}) {
      ASSERT_TRUE(c->task("ee").setTarget(target));
      if (c->numTasks() > 1) {
        ASSERT_TRUE(c->task("posture").setTarget(posture));
      }
    }
    const VectorX g = generalizedGravity(full->model(), d, state.q);
    // The top wrench from tau: J_1 (tau - g) = J_1 J_1^T w_1, as J_1 P_k = 0 below it.
    auto topWrench = [&](Controller& c) {
      const Command& cmd = c.update(state, 0.0);
      EXPECT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
      const MatrixX J = dynamic_cast<const MotionTask&>(c.task("ee")).jacobian();
      return VectorX((J * J.transpose()).ldlt().solve(J * (cmd.tau - g)));
    };
    const VectorX w_full = topWrench(*full);
    const VectorX w_top = topWrench(*top);
    EXPECT_LT((w_full - w_top).norm(), 1e-7 * (1.0 + w_top.norm())) << s;
    const Command& cmd = bounded->update(state, 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    EXPECT_LE(cmd.tau.cwiseAbs().maxCoeff(), 15.0 * (1.0 + 1e-9)) << s;
    if (cmd.tau.cwiseAbs().maxCoeff() > 15.0 * (1.0 - 1e-6)) ++active;
  }
  EXPECT_GT(active, 0) << "the torque bound was never active";
}

TEST(GhcQuasiStatic, HumanoidRootIsInStaticEquilibriumWithinBounds) {
  const std::string yaml =
      "robot: {urdf: " + test::projectModel("humanoid32") + ", base: floating}\n"
      "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}\n"
      "tasks:\n"
      "  - {name: posture, type: posture, kp: 30, kd: 5}\n"
      "constraints:\n"
      "  - {name: dynamics, type: equation-of-motion}\n"
      "  - {name: left_foot, type: contact, frame: l_sole, contact_type: planar}\n"
      "  - {name: right_foot, type: contact, frame: r_sole, contact_type: planar}\n"
      "  - {name: lf, type: friction-cone, contact: left_foot, mu: 0.6, facets: 4}\n"
      "  - {name: rf, type: friction-cone, contact: right_foot, mu: 0.6, facets: 4}\n"
      "  - {name: lc, type: cop, contact: left_foot, x: [-0.07, 0.07], y: [-0.03, 0.03]}\n"
      "  - {name: rc, type: cop, contact: right_foot, x: [-0.07, 0.07], y: [-0.03, 0.03]}\n"
      "  - {name: torques, type: torque-limits, limit: 40}\n"
      "solver: {type: ghc-quasistatic, ghc-quasistatic: {regularization: 1.0e-8}}\n";
  auto c = build(yaml);
  const Model& m = c->model();
  const VariableLayout& layout = c->layout();
  Data d(m);
  std::mt19937 gen(13);
  Matrix6X Jf = Matrix6X::Zero(6, m.nv);
  for (int s = 0; s < kProblems; ++s) {
    RobotState state = randomState(*c, gen, 7, 0.05);
    ASSERT_TRUE(c->task("posture").setTarget(0.3 * randomPosture(m.nv - 6, gen)));
    const Command& cmd = c->update(state, 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << s << ": " << cmd.message;
    computeControlQuantities(m, d, state);
    // The posture task's wrench has no root rows (P = I, J = [0 I]): the
    // contacts alone hold the root against gravity, J_c,u^T w_c = g_u.
    VectorX contact = VectorX::Zero(m.nv);
    for (const ContactVariable& cv : layout.contacts()) {
      frameJacobian(m, d, cv.frame, ReferenceFrame::Local, Jf);
      contact += Jf.topRows(cv.dimension).transpose() * cmd.wrenches.segment(cv.offset - layout.wrenchOffset(), cv.dimension);
    }
    const VectorX g = generalizedGravity(m, d, state.q);
    EXPECT_LT((contact.head(6) - g.head(6)).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + g.head(6).cwiseAbs().maxCoeff())) << s;
    EXPECT_LE(cmd.tau.cwiseAbs().maxCoeff(), 40.0 * (1.0 + 1e-9)) << s;
    // Unilateral: both feet push on the ground (normal force on the robot > 0).
    EXPECT_GT(cmd.wrenches[2], -1e-9);
    EXPECT_GT(cmd.wrenches[8], -1e-9);
    // qdd is the forward dynamics of the command.
    VectorX generalized = contact;
    generalized.tail(m.nv - 6) += cmd.tau;
    EXPECT_LT((d.M * cmd.qdd + d.nle - generalized).cwiseAbs().maxCoeff(), 1e-7 * (1.0 + generalized.cwiseAbs().maxCoeff()));
  }
}

// wrench_regularization weighs the contact wrenches apart from the task
// wrenches. A CoM task's wrench acts on the root, so the feet must carry it:
// the total horizontal contact force is the CoM task's wrench. With light
// contact regularisation it is the task's w* = Kp e (at rest) to 1e-4; with
// heavy regularisation the QP trades the task's objective for smaller contact
// wrenches and the push shrinks.
TEST(GhcQuasiStatic, WrenchRegularizationWeighsTheContactWrenches) {
  auto yaml = [](const std::string& extra) {
    return "robot: {urdf: " + test::projectModel("humanoid32") + ", base: floating}\n"
           "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}\n"
           "tasks:\n"
           "  - {name: com, type: com, horizontal: true, kp: 2000, kd: 200, target: [0.03, 0.01]}\n"
           "  - {name: posture, type: posture, kp: 30, kd: 5}\n"
           "constraints:\n"
           "  - {name: dynamics, type: equation-of-motion}\n"
           "  - {name: left_foot, type: contact, frame: l_sole, contact_type: planar}\n"
           "  - {name: right_foot, type: contact, frame: r_sole, contact_type: planar}\n"
           "levels: [[com], [posture]]\n"
           "solver: {type: ghc-quasistatic, ghc-quasistatic: {regularization: 1.0e-6" + extra + "}}\n";
  };
  struct Push {
    Eigen::Vector2d contacts, desired;
  };
  auto push = [&](const std::string& extra) {
    auto c = build(yaml(extra));
    const Command& cmd = c->update(c->initialState(), 0.0);
    EXPECT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    Push p;  // feet flat and aligned with the world: local force axes are world axes
    p.contacts = cmd.wrenches.segment<2>(0) + cmd.wrenches.segment<2>(6);
    p.desired = 2000.0 * c->task("com").error().head<2>();
    return p;
  };
  const Push light = push(", wrench_regularization: 1.0e-9");
  const Push heavy = push(", wrench_regularization: 1.0");
  ASSERT_GT(light.desired.norm(), 10.0);
  EXPECT_LT((light.contacts - light.desired).norm(), 1e-4 * light.desired.norm());
  EXPECT_LT(heavy.contacts.norm(), 0.8 * heavy.desired.norm());
  EXPECT_THROW(build(yaml(", wrench_regularization: -1")), ConfigError);
}

}  // namespace
}  // namespace hierarch
