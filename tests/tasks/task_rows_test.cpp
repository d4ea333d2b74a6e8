// Every task plugin's rows against their definition: Jacobians and drifts by
// finite differences along q (+) v t, the PD law of b, selection, local axes,
// wrench rows on the contact variables, the force task (its row against the
// position rows of its frame, the admittance law, the quasi-static wrench,
// the measurement channel), posture hold and gain maps, configuration errors.
#include <gtest/gtest.h>

#include <cmath>

#include "hierarch/spatial/lie_group.hpp"
#include "support/task_fixture.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

using test::TaskFixture;

constexpr double kStep = 1e-6;

RobotState randomState(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s;
  s.q = randomConfiguration(model, rng);
  s.v = VectorX(model.nv);
  for (int i = 0; i < model.nv; ++i) s.v[i] = u(rng);
  return s;
}

RobotState displaced(const Model& model, const RobotState& s, const VectorX& direction, double step) {
  RobotState out = s;
  integrate(model, s.q, direction, step, out.q);
  return out;
}

/// For a motion task: J against -d(error)/dq (error = ref - x, fixed ref),
/// drift against d/dt (J v) along q (+) v t, and b = Kp e - Kd J v - drift.
void expectMotionTaskConsistent(TaskFixture& f, Task& task, const RobotState& s) {
  auto& motion = dynamic_cast<MotionTask&>(task);
  f.update(task, s);
  const MatrixX jacobian = motion.jacobian();
  const VectorX drift = motion.drift();
  const int n = motion.fullDimension();
  const MatrixX a = task.matrix();
  const VectorX b = task.vector();
  const VectorX e = task.error();

  MatrixX fd(n, f.model.nv);
  for (int k = 0; k < f.model.nv; ++k) {
    const VectorX dir = VectorX::Unit(f.model.nv, k);
    f.update(task, displaced(f.model, s, dir, kStep));
    const VectorX ep = task.error();
    f.update(task, displaced(f.model, s, dir, -kStep));
    fd.col(k) = -(ep - task.error()) / (2 * kStep);
  }
  EXPECT_LT((jacobian - fd).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, jacobian.cwiseAbs().maxCoeff()))
      << task.type() << "\n" << jacobian << "\nfd\n" << fd;

  f.update(task, displaced(f.model, s, s.v, kStep));
  const VectorX jv_plus = motion.jacobian() * s.v;
  f.update(task, displaced(f.model, s, s.v, -kStep));
  const VectorX jv_minus = motion.jacobian() * s.v;
  const VectorX drift_fd = (jv_plus - jv_minus) / (2 * kStep);
  EXPECT_LT((drift - drift_fd).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, drift_fd.cwiseAbs().maxCoeff()))
      << task.type() << " drift " << drift.transpose() << " fd " << drift_fd.transpose();

  // The acceleration rows: A = [J 0 0], b = Kp e + Kd (0 - J v) - drift.
  const VectorX expected_b = motion.kp().cwiseProduct(e) - motion.kd().cwiseProduct(jacobian * s.v) - drift;
  EXPECT_LT((a.leftCols(f.model.nv) - jacobian).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(a.rightCols(a.cols() - f.model.nv).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT((b - expected_b).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, b.cwiseAbs().maxCoeff()));
}

/// A target string equal to the current pose of the frame, in the mode's encoding.
std::string currentTarget(TaskFixture& f, const RobotState& s, const std::string& frame, const std::string& mode) {
  f.update(*f.make("posture", ""), s);
  const Transform pose = f.data.oMf[f.model.frameIndex(frame)];
  const Eigen::Quaterniond quat(pose.rotation);
  std::ostringstream t;
  t.precision(17);
  if (mode != "orientation") t << pose.translation.x() << ", " << pose.translation.y() << ", " << pose.translation.z();
  if (mode == "pose") t << ", ";
  if (mode != "position") t << quat.x() << ", " << quat.y() << ", " << quat.z() << ", " << quat.w();
  return "[" + t.str() + "]";
}

TEST(TaskRows, CartesianPositionOrientationPoseMatchFiniteDifferences) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  std::mt19937 rng(1);
  for (const std::string mode : {"position", "orientation", "pose"}) {
    SCOPED_TRACE(mode);
    const RobotState s = randomState(f.model, rng);
    // Target = current pose: the log-map error is then differentiable with unit slope.
    const auto task = f.make("cartesian", "{frame: lwr_ee, mode: " + mode + ", kp: 30, kd: 20, target: " +
                                              currentTarget(f, s, "lwr_ee", mode) + "}");
    expectMotionTaskConsistent(f, *task, s);
  }
}

// In local axes the task is the world equation seen in the frame's axes:
// R^T (J qdd + Jdot v) = R^T xdd*, so A, b and e are the world ones rotated.
TEST(TaskRows, CartesianLocalAxesRotateTheWorldRows) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  std::mt19937 rng(5);
  for (const std::string mode : {"position", "orientation", "pose"}) {
    SCOPED_TRACE(mode);
    const RobotState s = randomState(f.model, rng);
    const std::string target = "target: " + currentTarget(f, randomState(f.model, rng), "lwr_ee", mode);
    const auto world = f.make("cartesian", "{frame: lwr_ee, mode: " + mode + ", " + target + "}");
    const auto local = f.make("cartesian", "{frame: lwr_ee, axes: local, mode: " + mode + ", " + target + "}");
    f.update(*world, s);
    f.update(*local, s);
    const Matrix3 rt = f.data.oMf[f.model.frameIndex("lwr_ee")].rotation.transpose();
    for (int block = 0; block < world->dimension(); block += 3) {
      EXPECT_LT((local->matrix().middleRows(block, 3) - rt * world->matrix().middleRows(block, 3)).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((local->vector().segment<3>(block) - rt * world->vector().segment<3>(block)).norm(), 1e-10);
      EXPECT_LT((local->error().segment<3>(block) - rt * world->error().segment<3>(block)).norm(), 1e-12);
    }
    EXPECT_GT(world->error().norm(), 1e-3);  // a real, non-zero error was compared
  }
}

TEST(TaskRows, CartesianErrorPointsToTheTarget) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  const RobotState s{neutralConfiguration(f.model), VectorX::Zero(f.model.nv), {}};
  const auto task = f.make("cartesian", "{frame: lwr_ee, target: [0.1, 0.2, 1.0]}");
  f.update(*task, s);
  // lwr_ee is 1.178 m above the base at q = 0 (docs/models.md).
  EXPECT_NEAR(task->error()[0], 0.1, 1e-9);
  EXPECT_NEAR(task->error()[1], 0.2, 1e-9);
  EXPECT_NEAR(task->error()[2], 1.0 - 1.178, 1e-9);
}

TEST(TaskRows, SelectionKeepsTheChosenAxesInLocalFrame) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  std::mt19937 rng(2);
  const RobotState s = randomState(f.model, rng);
  const auto full = f.make("cartesian", "{frame: lwr_ee, axes: local, target: [0.3, 0.1, 0.5]}");
  const auto z_only = f.make("cartesian", "{frame: lwr_ee, axes: local, selection: [0, 0, 1], target: [0.3, 0.1, 0.5]}");
  f.update(*full, s);
  f.update(*z_only, s);
  ASSERT_EQ(z_only->dimension(), 1);
  EXPECT_LT((z_only->matrix().row(0) - full->matrix().row(2)).norm(), 1e-14);
  EXPECT_NEAR(z_only->vector()[0], full->vector()[2], 1e-12);
  // Local rows are the world rows seen in the frame's axes.
  const auto world = f.make("cartesian", "{frame: lwr_ee, axes: world, target: [0.3, 0.1, 0.5]}");
  f.update(*world, s);
  const Matrix3 r = f.data.oMf[f.model.frameIndex("lwr_ee")].rotation;
  EXPECT_LT((full->matrix() - r.transpose() * world->matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TaskRows, PostureComAndMomentumOnTheHumanoid) {
  TaskFixture f(test::projectModel("humanoid32"));
  std::mt19937 rng(3);
  const RobotState s = randomState(f.model, rng);
  expectMotionTaskConsistent(f, *f.make("posture", "{joints: [l_knee, r_knee, torso_pitch], target: [0.3, 0.2, 0.1], kp: 10}"), s);
  expectMotionTaskConsistent(f, *f.make("com", "{target: [0.0, 0.01, 0.5], kp: 20, kd: 5}"), s);
  expectMotionTaskConsistent(f, *f.make("com", "{horizontal: true, target: [0.02, 0.0]}"), s);
}

TEST(TaskRows, MomentumTaskIsCoMPdOnLinearAndDampingOnAngularMomentum) {
  TaskFixture f(test::projectModel("humanoid32"));
  std::mt19937 rng(4);
  const RobotState s = randomState(f.model, rng);
  const auto task = f.make("momentum", "{target: [0.05, 0.0, 0.55], kp: 25, kd: 10}");
  f.update(*task, s);
  const Matrix6X ag = centroidalMomentumMatrix(f.model, f.data, s.q);
  const Vector3 com = f.data.com;
  const Vector6 h = ag * s.v;
  const Vector6 drift = centroidalMomentumDrift(f.model, f.data, s.q, s.v);
  const double m = f.model.totalMass();
  Vector6 expected;
  expected.head<3>() = 25.0 * m * (Vector3(0.05, 0.0, 0.55) - com) - 10.0 * h.head<3>() - drift.head<3>();
  expected.tail<3>() = -10.0 * h.tail<3>() - drift.tail<3>();
  EXPECT_LT((task->vector() - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
  EXPECT_LT((task->matrix().leftCols(f.model.nv) - ag).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TaskRows, WrenchTaskWritesOnItsContactVariables) {
  const std::string urdf = test::projectModel("humanoid32");
  const Model model = buildModelFromUrdfFile(urdf);
  TaskFixture f(urdf, {{"left_foot", model.frameIndex("l_sole"), 6}, {"right_hand", model.frameIndex("r_hand"), 3}});
  const RobotState s{neutralConfiguration(f.model), VectorX::Zero(f.model.nv), {}};
  const auto normal = f.make("wrench", "{contact: right_hand, component: normal, target: 30}");
  f.update(*normal, s);
  ASSERT_EQ(normal->dimension(), 1);
  const int z = f.layout.contacts()[1].offset + 2;
  EXPECT_EQ(normal->matrix()(0, z), 1.0);
  EXPECT_EQ(normal->matrix().cwiseAbs().sum(), 1.0);
  EXPECT_EQ(normal->vector()[0], 30.0);

  // With a measured wrench the proportional term acts: w* = w_ref + kp (w_ref - w).
  const auto regulated = f.make("wrench", "{contact: left_foot, target: [0, 0, 150, 0, 0, 0], kp: 0.5}");
  RobotState measured = s;
  measured.measured_wrenches = VectorX::Zero(f.layout.numWrenches());
  measured.measured_wrenches[2] = 140.0;
  f.update(*regulated, measured);
  EXPECT_NEAR(regulated->vector()[2], 150.0 + 0.5 * 10.0, 1e-12);
  EXPECT_NEAR(regulated->error()[2], 10.0, 1e-12);
}

TEST(TaskRows, PostureHoldTakesTheConfigurationOfTheFirstUpdate) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  const auto task = f.make("posture", "{target: hold, kp: 10, kd: 0}");
  std::mt19937 rng(3);
  RobotState s = randomState(f.model, rng);
  const VectorX first = s.q;
  f.update(*task, s);
  EXPECT_EQ(task->error().cwiseAbs().maxCoeff(), 0.0);
  s.q.array() += 0.1;
  f.update(*task, s);
  EXPECT_LT((task->error() + VectorX::Constant(f.model.nv, 0.1)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((task->target() - first).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(TaskRows, PostureGainsPerJointName) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  const auto task = f.make("posture", "{kp: {default: 40, lwr_joint_6: 4}, kd: {lwr_joint_6: 0.5}}");
  const auto& m = dynamic_cast<const MotionTask&>(*task);
  const int a6 = f.model.bodies[f.model.jointBodyIndex("lwr_joint_6")].idx_v;
  for (int k = 0; k < f.model.nv; ++k) {
    EXPECT_EQ(m.kp()[k], k == a6 ? 4.0 : 40.0) << k;
    EXPECT_NEAR(m.kd()[k], k == a6 ? 0.5 : 2.0 * std::sqrt(40.0), 1e-12) << k;
  }
  EXPECT_THROW(f.make("posture", "{kp: {lwr_joint_9: 4}}"), ConfigError);
  EXPECT_THROW(f.make("posture", "{kp: {default: -1}}"), ConfigError);
  EXPECT_THROW(f.make("cartesian", "{frame: lwr_ee, kp: {x: 3}}"), ConfigError);
}

TEST(TaskRows, SetTargetChecksSizeAndFiniteness) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  const auto task = f.make("cartesian", "{frame: lwr_ee, mode: pose}");
  EXPECT_EQ(task->targetSize(), 7);
  VectorX pose(7);
  pose << 0.1, 0.2, 0.3, 0, 0, 0, 1;
  EXPECT_TRUE(task->setTarget(pose));
  EXPECT_FALSE(task->setTarget(VectorX::Zero(3)));
  pose[0] = std::nan("");
  EXPECT_FALSE(task->setTarget(pose));
  EXPECT_NEAR(task->target()[1], 0.2, 1e-15);
}

std::string configErrorOf(TaskFixture& f, const std::string& type, const std::string& yaml) {
  try {
    f.make(type, yaml, "ee");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TaskRows, ConfigurationErrorsNameFileLineTaskAndKey) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  std::string m = configErrorOf(f, "cartesian", "frame: lwr_ef\n");
  EXPECT_NE(m.find("task.yaml:1: task 'ee': key 'frame'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'lwr_ee'"), std::string::npos) << m;
  m = configErrorOf(f, "cartesian", "frame: lwr_ee\nmode: twist\n");
  EXPECT_NE(m.find("task.yaml:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("'mode'"), std::string::npos) << m;
  m = configErrorOf(f, "cartesian", "frame: lwr_ee\ntarget: [1, 2]\n");
  EXPECT_NE(m.find("expected 3 numbers, got 2"), std::string::npos) << m;
  m = configErrorOf(f, "cartesian", "frame: lwr_ee\nkpp: 3\n");
  EXPECT_NE(m.find("task.yaml:2: task 'ee': unknown key 'kpp' (did you mean 'kp'?)"), std::string::npos) << m;
  m = configErrorOf(f, "posture", "joints: [lwr_joint_9]\n");
  EXPECT_NE(m.find("unknown joint 'lwr_joint_9'"), std::string::npos) << m;
  m = configErrorOf(f, "cartesian", "frame: lwr_ee\nkp: fast\n");
  EXPECT_NE(m.find("expected a number, got 'fast'"), std::string::npos) << m;
  m = configErrorOf(f, "wrench", "contact: nowhere\n");
  EXPECT_NE(m.find("unknown contact 'nowhere'"), std::string::npos) << m;
}

TEST(ForceTask, RowIsTheDirectionTimesThePositionRowsOfTheFrame) {
  TaskFixture f(test::projectModel("humanoid32"));
  const auto force = f.make("force", "{frame: r_hand, direction: [1, 2, -2], target: 30, kp: 0.05, kd: 8}");
  const auto position = f.make("cartesian", "{frame: r_hand, mode: position}");
  const Vector3 n = Vector3(1, 2, -2) / 3.0;
  std::mt19937 rng(5);
  for (int s = 0; s < 10; ++s) {
    const RobotState state = randomState(f.model, rng);
    const double measured = 10.0 * s;
    ASSERT_TRUE(force->setMeasurement(VectorX::Constant(1, measured)));
    f.update(*force, state);
    f.update(*position, state);
    const auto& fm = dynamic_cast<const MotionTask&>(*force);
    const auto& pm = dynamic_cast<const MotionTask&>(*position);
    const Eigen::RowVectorXd row = n.transpose() * pm.jacobian();
    ASSERT_EQ(force->dimension(), 1);
    EXPECT_LT((fm.jacobian().row(0) - row).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(fm.drift()[0], n.dot(pm.drift()), 1e-12);
    // Admittance: xdd* = Kp (F_ref - F) - Kd n^T v; b = xdd* - drift.
    const double e = 30.0 - measured;
    EXPECT_NEAR(force->error()[0], e, 1e-12);
    EXPECT_NEAR(force->vector()[0], 0.05 * e - 8.0 * row.dot(state.v) - n.dot(pm.drift()), 1e-9);
    EXPECT_LT((force->matrix().row(0).head(f.model.nv) - row).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ForceTask, QuasiStaticWrenchIsTheReferencePlusForceFeedback) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  const auto task = f.make("force", "{frame: lwr_ee, direction: [0, 0, -1], target: 20, force_kp: 0.5, force_ki: 4}");
  const RobotState s{neutralConfiguration(f.model), VectorX::Zero(f.model.nv), {}};
  ASSERT_TRUE(task->setMeasurement(VectorX::Constant(1, 12.0)));
  const auto& motion = dynamic_cast<const MotionTask&>(*task);
  const ControlContext ctx{f.model, f.data, s, f.layout, 0.0, 0.001};
  VectorX w(1);
  double integral = 0.0;
  for (int k = 1; k <= 5; ++k) {
    f.update(*task, s);
    integral += 8.0 * 0.001;
    motion.desiredWrench(ctx, w);
    EXPECT_NEAR(w[0], 20.0 + 0.5 * 8.0 + 4.0 * integral, 1e-12) << k;
  }
  // reset() clears the integral.
  task->reset();
  f.update(*task, s);
  motion.desiredWrench(ctx, w);
  EXPECT_NEAR(w[0], 20.0 + 0.5 * 8.0 + 4.0 * 0.008, 1e-12);
  // The default of a motion task is its PID as a spring-damper.
  const auto ee = f.make("cartesian", "{frame: lwr_ee, mode: position, target: [0.3, 0.1, 0.6], kp: 40, kd: 9}");
  f.update(*ee, s);
  const auto& em = dynamic_cast<const MotionTask&>(*ee);
  VectorX w3(3);
  em.desiredWrench(ctx, w3);
  EXPECT_LT((w3 - 40.0 * ee->error()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ForceTask, MeasurementAndTargetChecks) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  const auto task = f.make("force", "{frame: lwr_ee, direction: [0, 0, -1]}");
  EXPECT_EQ(task->measurementSize(), 1);
  EXPECT_EQ(task->targetSize(), 1);
  EXPECT_FALSE(task->setMeasurement(VectorX::Zero(2)));
  EXPECT_FALSE(task->setMeasurement(VectorX::Constant(1, std::nan(""))));
  EXPECT_FALSE(task->setTarget(VectorX::Constant(1, INFINITY)));
  EXPECT_TRUE(task->setTarget(VectorX::Constant(1, 15.0)));
  EXPECT_EQ(task->target()[0], 15.0);
  // Defaults in force units: Kp 0.02 (m/s^2)/N, Kd 10 1/s.
  const auto& motion = dynamic_cast<const MotionTask&>(*task);
  EXPECT_EQ(motion.kp()[0], 0.02);
  EXPECT_EQ(motion.kd()[0], 10.0);
  // Tasks without a sensor refuse measurements.
  const auto posture = f.make("posture", "");
  EXPECT_EQ(posture->measurementSize(), 0);
  EXPECT_FALSE(posture->setMeasurement(VectorX::Zero(1)));
}

TEST(ForceTask, ConfigurationErrorsNameTheKey) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  EXPECT_NE(configErrorOf(f, "force", "{frame: lwr_ee, direction: [0, 0, 0]}").find("direction"), std::string::npos);
  EXPECT_NE(configErrorOf(f, "force", "{frame: lwr_ee}").find("direction"), std::string::npos);
  EXPECT_NE(configErrorOf(f, "force", "{frame: nowhere, direction: [0, 0, 1]}").find("frame"), std::string::npos);
  EXPECT_NE(configErrorOf(f, "force", "{frame: lwr_ee, direction: [0, 0, 1], force_kp: -1}").find("force_kp"),
            std::string::npos);
  EXPECT_NE(configErrorOf(f, "force", "{frame: lwr_ee, direction: [0, 0, 1], drection: 2}").find("drection"), std::string::npos);
}

}  // namespace
}  // namespace hierarch
