// Frames declared in a controller configuration (`frames:`, docs/config.md
// "Frames") and addFrame: the frame sits at its offset on its parent link,
// tasks and constraints resolve it, and mistakes are errors at file:line.
#include <gtest/gtest.h>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/config_error_message.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

std::string config(const std::string& frames, const std::string& task_frame = "tool_tip") {
  return "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n" + frames +
         "tasks:\n"
         "  - {name: tip, type: cartesian, frame: " + task_frame + ", target: [0.4, 0.1, 0.5]}\n"
         "solver: {type: weighted}\n";
}

const std::string kTool =
    "frames:\n"
    "  - {name: tool_tip, parent: lwr_ee, xyz: [0.0, 0.0, 0.12], rpy: [0.0, 1.5707963267948966, 0.0]}\n";

TEST(AddFrame, PlacesTheFrameAtItsOffsetOnTheParentLink) {
  Model model = buildModelFromUrdfFile(test::projectModel("kuka_lwr4"));
  const Transform offset(rotationFromRollPitchYaw(Vector3(0.1, -0.2, 0.3)), Vector3(0.01, 0.02, 0.12));
  const int tip = addFrame(model, "tool_tip", "lwr_ee", offset);
  EXPECT_EQ(tip, model.numFrames() - 1);
  Data data(model);
  const VectorX q = VectorX::LinSpaced(7, -0.5, 0.7);
  forwardKinematics(model, data, q);
  const Transform expected = data.oMf[model.frameIndex("lwr_ee")] * offset;
  EXPECT_LT((data.oMf[tip].translation - expected.translation).norm(), 1e-14);
  EXPECT_LT((data.oMf[tip].rotation - expected.rotation).norm(), 1e-14);
  // URDF's rpy convention: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Matrix3 r = rotationFromRollPitchYaw(Vector3(0.0, 0.0, 0.5));
  EXPECT_NEAR(r(0, 1), -std::sin(0.5), 1e-15);
}

TEST(AddFrame, RefusesAnUnknownParentAndATakenName) {
  Model model = buildModelFromUrdfFile(test::projectModel("kuka_lwr4"));
  try {
    addFrame(model, "tool_tip", "lwr_e", Transform());
    ADD_FAILURE() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 'tool_tip': unknown parent link 'lwr_e' (did you mean 'lwr_ee'?)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(addFrame(model, "lwr_elbow", "lwr_ee", Transform()), ModelError);
}

TEST(DeclaredFrames, TasksUseAFrameDeclaredInTheConfig) {
  const auto controller = Controller::fromConfig(ConfigNode::loadString(config(kTool), "tool.yaml"));
  const Model& model = controller->model();
  ASSERT_TRUE(model.hasFrame("tool_tip"));
  const RobotState state = controller->initialState();
  const Command& cmd = controller->update(state, 0.0);
  ASSERT_TRUE(isSolved(cmd.status)) << cmd.message;
  Data data(model);
  forwardKinematics(model, data, state.q);
  const Vector3 tip = data.oMf[model.frameIndex("tool_tip")].translation;
  const Vector3 ee = data.oMf[model.frameIndex("lwr_ee")].translation;
  EXPECT_NEAR((tip - ee).norm(), 0.12, 1e-12);
  EXPECT_NEAR(cmd.tasks[0].error, (Vector3(0.4, 0.1, 0.5) - tip).norm(), 1e-12);
}

TEST(DeclaredFrames, MistakesAreErrorsAtTheirLine) {
  auto error = [](const std::string& frames) {
    return test::configError([&] { Controller::fromConfig(ConfigNode::loadString(config(frames), "tool.yaml")); });
  };
  EXPECT_EQ(error("frames:\n  - {name: tool_tip, parent: lwr_e}\n"),
            "tool.yaml:3: frame 'tool_tip': key 'parent': unknown parent link 'lwr_e' (did you mean 'lwr_ee'?) in "
            "model 'kuka_lwr4'");
  EXPECT_EQ(error("frames:\n  - {name: tool_tip, parent: lwr_ee}\n  - {name: tool_tip, parent: lwr_elbow}\n"),
            "tool.yaml:4: frame 'tool_tip': key 'name': the model already has a frame 'tool_tip' (a URDF link or a "
            "frame declared above)");
  EXPECT_EQ(error("frames:\n  - {name: lwr_ee, parent: lwr_elbow}\n"),
            "tool.yaml:3: frame 'lwr_ee': key 'name': the model already has a frame 'lwr_ee' (a URDF link or a frame "
            "declared above)");
  EXPECT_EQ(error("frames:\n  - {name: tool_tip, parent: lwr_ee, xyz: [0, 0]}\n"),
            "tool.yaml:3: frame 'tool_tip': key 'xyz': expected 3 numbers, got 2");
  EXPECT_EQ(error("frames:\n  - {name: tool_tip, parent: lwr_ee, rpi: [0, 0, 0]}\n"),
            "tool.yaml:3: frame 'tool_tip': unknown key 'rpi' (did you mean 'rpy'?)");
  // A task naming a frame that nobody declared says so, as before.
  EXPECT_NE(test::configError([] {
              Controller::fromConfig(ConfigNode::loadString(config("", "tool_tip"), "tool.yaml"));
            }).find("unknown frame 'tool_tip'"),
            std::string::npos);
}

}  // namespace
}  // namespace hierarch
