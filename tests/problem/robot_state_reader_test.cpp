// readRobotState (a --state file, a config's initial_state): unknown keys,
// non-finite values and wrong kinds are ConfigErrors at their line.
#include <gtest/gtest.h>

#include <string>

#include "hierarch/model.hpp"
#include "hierarch/problem/robot_state_reader.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

std::string stateError(const Model& model, const std::string& yaml) {
  try {
    readRobotState(model, ConfigNode::loadString(yaml, "state.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

TEST(RobotStateReader, AnUnknownKeyIsRejectedWithASuggestion) {
  const Model kuka = buildModelFromUrdfFile(test::projectModel("kuka_lwr4"));
  // `joint:` for `joints:` used to leave the state neutral without a word.
  EXPECT_EQ(stateError(kuka, "v: [0, 0, 0, 0, 0, 0, 0]\njoint: {lwr_joint_2: 0.6}\n"),
            "state.yaml:2: unknown key 'joint' (did you mean 'joints'?)");
  EXPECT_EQ(stateError(kuka, "velocity: 1\n").rfind("state.yaml:1: unknown key 'velocity'", 0), 0u);
}

TEST(RobotStateReader, NonFiniteValuesAndWrongKindsAreRejected) {
  const Model kuka = buildModelFromUrdfFile(test::projectModel("kuka_lwr4"));
  EXPECT_EQ(stateError(kuka, "joints: {lwr_joint_2: .nan}\n"), "state.yaml:1: the configuration has a non-finite entry");
  EXPECT_EQ(stateError(kuka, "v: [0, 0, .inf, 0, 0, 0, 0]\n"), "state.yaml:1: key 'v': has a non-finite entry");
  EXPECT_EQ(stateError(kuka, "joints: [lwr_joint_2]\n"), "state.yaml:1: key 'joints': expected a map of joint name: position");
  EXPECT_EQ(stateError(kuka, "q: [1, 2]\n"), "state.yaml:1: key 'q': expected 7 numbers, got 2");
  const Model humanoid = buildModelFromUrdfFile(test::projectModel("humanoid32"));
  EXPECT_EQ(stateError(humanoid, "joints: {root_joint: 1}\n").rfind("state.yaml:1: key 'root_joint': joint 'root_joint' is not a one-DoF joint", 0), 0u);
}

TEST(RobotStateReader, AValidStateStillReads) {
  const Model kuka = buildModelFromUrdfFile(test::projectModel("kuka_lwr4"));
  const RobotState s = readRobotState(kuka, ConfigNode::loadString("joints: {lwr_joint_2: 0.6}\nv: 0.5\n", "state.yaml"));
  EXPECT_EQ(s.q[kuka.bodies[kuka.jointBodyIndex("lwr_joint_2")].idx_q], 0.6);
  EXPECT_EQ(s.v, VectorX::Constant(7, 0.5));
}

}  // namespace
}  // namespace hierarch
