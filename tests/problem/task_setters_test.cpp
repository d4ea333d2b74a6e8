// Task::setWeight and MotionTask::setGains validate what they are given (they
// run outside the control step and may throw): negative or non-finite values
// and wrong sizes are ConfigErrors naming the task, and change nothing.
#include <gtest/gtest.h>

#include "support/config_error_message.hpp"

#include <limits>
#include <string>

#include "support/task_fixture.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::configError;

TEST(TaskSetters, SetWeightRejectsNegativeAndNonFiniteWeights) {
  test::TaskFixture f(test::projectModel("kuka_lwr4"));
  const auto task = f.make("cartesian", "{frame: lwr_ee, weight: 0.5}", "ee");
  for (const double w : {-1.0, -1e-300, kInf, -kInf, kNaN}) {
    SCOPED_TRACE(w);
    const std::string error = configError([&] { task->setWeight(w); });
    EXPECT_EQ(error.rfind("task 'ee': setWeight: the weight must be a finite non-negative number, got ", 0), 0u) << error;
    EXPECT_EQ(task->weight(), 0.5);  // unchanged
  }
  task->setWeight(0.0);
  EXPECT_EQ(task->weight(), 0.0);
  task->setWeight(1e6);
  EXPECT_EQ(task->weight(), 1e6);
}

TEST(TaskSetters, SetGainsRejectsWrongSizesNegativeAndNonFiniteGains) {
  test::TaskFixture f(test::projectModel("kuka_lwr4"));
  auto task_owner = f.make("cartesian", "{frame: lwr_ee, mode: position, kp: 10, kd: 5}", "ee");
  auto* task = dynamic_cast<MotionTask*>(task_owner.get());
  ASSERT_NE(task, nullptr);
  const VectorX good = VectorX::Constant(3, 4.0);
  EXPECT_EQ(configError([&] { task->setGains(VectorX::Constant(2, 1.0), good); }),
            "task 'ee': setGains: kp has 2 entries, expected 3");
  EXPECT_EQ(configError([&] { task->setGains(good, VectorX::Constant(6, 1.0)); }),
            "task 'ee': setGains: kd has 6 entries, expected 3");
  for (const double bad : {-1.0, kInf, kNaN}) {
    SCOPED_TRACE(bad);
    VectorX k = good;
    k[1] = bad;
    EXPECT_EQ(configError([&] { task->setGains(k, good); }), "task 'ee': setGains: kp must be finite and non-negative");
    EXPECT_EQ(configError([&] { task->setGains(good, k); }), "task 'ee': setGains: kd must be finite and non-negative");
  }
  EXPECT_EQ(task->kp(), VectorX::Constant(3, 10.0));  // unchanged by the refused calls
  EXPECT_EQ(task->kd(), VectorX::Constant(3, 5.0));
  task->setGains(good, VectorX::Zero(3));
  EXPECT_EQ(task->kp(), good);
  EXPECT_EQ(task->kd(), VectorX::Zero(3));
}

TEST(TaskSetters, TheConfigurationRejectsNonFiniteWeightsAndGainsToo) {
  test::TaskFixture f(test::projectModel("kuka_lwr4"));
  EXPECT_EQ(configError([&] { f.make("cartesian", "{frame: lwr_ee, weight: .inf}", "ee"); }),
            "task.yaml:1: task 'ee': key 'weight': must be a finite non-negative number");
  EXPECT_EQ(configError([&] { f.make("cartesian", "{frame: lwr_ee, kp: .nan}", "ee"); }),
            "task.yaml:1: task 'ee': key 'kp': gains must be finite and non-negative");
  EXPECT_EQ(configError([&] { f.make("cartesian", "{frame: lwr_ee, kd: [1, 2, .inf]}", "ee"); }),
            "task.yaml:1: task 'ee': key 'kd': gains must be finite and non-negative");
}

}  // namespace
}  // namespace hierarch
