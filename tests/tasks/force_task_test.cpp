// The `force` task: its one row against the position rows of the same frame
// (n^T J_lin, n^T drift), the admittance law of b for acceleration solvers,
// the quasi-static task wrench (desiredWrench), the measurement channel, and
// configuration errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/task_fixture.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

using test::TaskFixture;

RobotState randomState(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s;
  s.q = randomConfiguration(model, rng);
  s.v = VectorX(model.nv);
  for (int i = 0; i < model.nv; ++i) s.v[i] = u(rng);
  return s;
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

std::string configErrorOf(TaskFixture& f, const std::string& yaml) {
  try {
    f.make("force", yaml, "push");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ForceTask, ConfigurationErrorsNameTheKey) {
  TaskFixture f(test::projectModel("kuka_lwr4"));
  EXPECT_NE(configErrorOf(f, "{frame: lwr_ee, direction: [0, 0, 0]}").find("direction"), std::string::npos);
  EXPECT_NE(configErrorOf(f, "{frame: lwr_ee}").find("direction"), std::string::npos);
  EXPECT_NE(configErrorOf(f, "{frame: nowhere, direction: [0, 0, 1]}").find("frame"), std::string::npos);
  EXPECT_NE(configErrorOf(f, "{frame: lwr_ee, direction: [0, 0, 1], force_kp: -1}").find("force_kp"),
            std::string::npos);
  EXPECT_NE(configErrorOf(f, "{frame: lwr_ee, direction: [0, 0, 1], drection: 2}").find("drection"), std::string::npos);
}

}  // namespace
}  // namespace hierarch
