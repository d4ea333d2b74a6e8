// The SDK's task-sequencing state machine (docs/sequencing.md): transitions on
// time, on a measured signal, on a task's error converging, and custom ones;
// on_enter events applied through the Controller's run-time API; errors with
// the file and line.
#include <gtest/gtest.h>

#include "hierarch/problem/controller.hpp"
#include "hierarch/sequencing/task_sequencer.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

std::unique_ptr<Controller> arm() {
  const std::string yaml =
      "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n"
      "initial_state: {joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}}\n"
      "tasks:\n"
      "  - {name: ee, type: cartesian, frame: lwr_ee, kp: 100, kd: 20}\n"
      "  - {name: elbow, type: cartesian, frame: lwr_elbow, kp: 30, kd: 20}\n"
      "  - {name: posture, type: posture, kp: 30, kd: 20}\n"
      "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
      "levels: [[elbow], [ee], [posture]]\n"
      "solver: {type: ghc}\n";
  return Controller::fromConfig(ConfigNode::loadString(yaml, "arm.yaml"));
}

const char* const kSequence = R"(
signals: [hand_force]
states:
  - name: reach
    on_enter:
      - {at: 0.1, set_target: {task: ee, value: [0.4, 0.1, 0.5], duration: 0.2}}
    transitions:
      - {to: push, when: {signal: hand_force, above: 2.0}}
      - {to: done, after: 5.0}
  - name: push
    on_enter:
      - {hierarchy: {levels: [[ee], [elbow], [posture]], duration: 0.1}}
    transitions:
      - {to: done, when: {task: posture, error_below: 10.0, for: 0.05}}
  - name: done
)";

TEST(TaskSequencer, FollowsSignalsTimesAndConvergenceAndAppliesItsEvents) {
  auto c = arm();
  TaskSequencer s = TaskSequencer::fromConfig(ConfigNode::loadString(kSequence, "seq.yaml"));
  std::vector<std::string> log;
  s.on_state = [&](double t, const std::string& name) { log.push_back(std::to_string(t).substr(0, 5) + " " + name); };
  s.on_event = [&](double t, const ControllerEvent&, const std::string& text) {
    log.push_back(std::to_string(t).substr(0, 5) + " " + text);
  };
  const int force = s.signalIndex("hand_force");
  ASSERT_EQ(force, 0);
  s.start(*c, 0.0);
  EXPECT_EQ(s.currentStateName(), "reach");
  const RobotState state = c->initialState();
  for (int k = 0; k <= 600; ++k) {
    const double t = k * 0.001;
    s.setSignal(force, t < 0.4 ? 0.0 : 3.0);  // the hand touches at 0.4 s
    s.step(*c, t);
    c->update(state, t);
  }
  ASSERT_EQ(log.size(), 5u);
  EXPECT_EQ(log[0], "0.000 reach");
  EXPECT_EQ(log[1], "0.100 set_target ee over 0.2 s");
  EXPECT_EQ(log[2], "0.400 push");
  EXPECT_EQ(log[3], "0.400 hierarchy ee\u25B7elbow\u25B7posture over 0.1 s");
  EXPECT_EQ(log[4].substr(6), "done");  // 0.05 s after the posture error is below 10
  EXPECT_NEAR(std::stod(log[4].substr(0, 5)), 0.45, 0.0015);
  EXPECT_EQ(c->levels()[0], std::vector<std::string>{"ee"});
  EXPECT_TRUE(c->task("ee").target().isApprox(Eigen::Vector3d(0.4, 0.1, 0.5)));
  EXPECT_EQ(c->priority(c->taskIndex("elbow"), c->taskIndex("ee")), 1.0);
}

TEST(TaskSequencer, CustomConditionsAreTheApplicationsFlags) {
  auto c = arm();
  TaskSequencer::Options o;
  o.custom_conditions = {"on_contact"};
  TaskSequencer s = TaskSequencer::fromConfig(
      ConfigNode::loadString("[{name: a, transitions: [{to: b, on_contact: {frame: lwr_ee}}]}, {name: b}]", "c.yaml"), o);
  ASSERT_EQ(s.customTransitions().size(), 1u);
  EXPECT_EQ(s.customTransitions()[0]->custom, "on_contact");
  s.start(*c, 0.0);
  s.step(*c, 0.001);
  EXPECT_EQ(s.currentStateName(), "a");
  s.setFlag(0, true);
  s.step(*c, 0.002);
  EXPECT_EQ(s.currentStateName(), "b");
}

TEST(TaskSequencer, MistakesNameTheFileLineAndWhat) {
  auto message = [](const std::string& yaml, bool start) {
    try {
      TaskSequencer s = TaskSequencer::fromConfig(ConfigNode::loadString(yaml, "bad.yaml"));
      if (start) {
        auto c = arm();
        s.start(*c, 0.0);
      }
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("[{name: a, transitions: [{to: c, after: 1}]}, {name: b}]", false).find("unknown state 'c'"),
            std::string::npos);
  EXPECT_NE(message("[{name: a, transitions: [{to: a, when: {signal: f}}]}]", false)
                .find("a signal condition needs exactly one of 'above' and 'below'"),
            std::string::npos);
  EXPECT_NE(message("[{name: a, transitions: [{to: a}]}]", false).find("a transition needs exactly one condition"),
            std::string::npos);
  const std::string m = message("- name: a\n  on_enter:\n    - {set_target: {task: eee, value: [1, 2, 3]}}\n", true);
  EXPECT_NE(m.find("bad.yaml:3: "), std::string::npos) << m;
  EXPECT_NE(m.find("unknown task 'eee' (did you mean 'ee'?)"), std::string::npos) << m;
  EXPECT_NE(message("- name: a\n  on_enter:\n    - {set_target: {task: ee, value: [1, 2]}}\n", true)
                .find("task 'ee' takes 3 numbers, got 2"),
            std::string::npos);
  EXPECT_NE(message("[{name: a, on_enter: [{fly: {}}]}]", false).find("unknown key 'fly'"), std::string::npos);
  EXPECT_NE(message("[{name: a, on_enter: [{at: 1}]}]", false).find("no event: expected one of set_target, weight"),
            std::string::npos);
}

}  // namespace
}  // namespace hierarch
