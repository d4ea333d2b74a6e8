#include "hierarch/problem/robot_state_reader.hpp"

#include "hierarch/model/configuration.hpp"
#include "hierarch/model/model_error.hpp"

namespace hierarch {

RobotState readRobotState(const Model& model, const ConfigNode& node) {
  RobotState s;
  s.q = neutralConfiguration(model);
  s.v = VectorX::Zero(model.nv);
  if (!node.valid()) return s;
  if (!node.isMap()) node.fail("expected a map with q, base_pose, joints and/or v");
  if (node.has("q")) s.q = node.vector("q", model.nq);
  if (node.has("base_pose")) {
    if (model.base != BaseType::Floating) node.failAt("base_pose", "the robot has a fixed base");
    s.q.head<7>() = node.vector("base_pose", 7);
  }
  const ConfigNode joints = node.child("joints");
  if (joints.valid() && !joints.isMap()) node.failAt("joints", "expected a map of joint name: position");
  for (const auto& [joint, value] : joints.entries()) {
    int body = -1;
    try {
      body = model.jointBodyIndex(joint);
    } catch (const ModelError& e) {
      joints.fail(e.what());
    }
    if (!value.isScalar()) joints.failAt(joint, "expected a number");
    if (model.bodies[body].nq != 1) joints.failAt(joint, "joint '" + joint + "' is not a one-DoF joint (the floating base's pose goes under base_pose)");
    s.q[model.bodies[body].idx_q] = joints.get<double>(joint);
  }
  if (node.has("v")) s.v = node.vector("v", model.nv);
  if (!s.q.allFinite()) node.fail("the configuration has a non-finite entry");
  if (!s.v.allFinite()) node.failAt("v", "has a non-finite entry");
  // A misspelt key (e.g. `joint:` for `joints:`) would leave the state neutral
  // without a word.
  node.checkNoUnknownKeys();
  if (model.base == BaseType::Floating && s.q.segment<4>(3).norm() < 1e-9)
    node.fail("the base quaternion is zero");
  normalizeConfiguration(model, s.q);
  return s;
}

}  // namespace hierarch
