#pragma once
// The shipped humanoid32 with its six F/T sensor joints. The elbow, hip-yaw
// and sole joints hang from the (massless) sensor links, so splitting the
// model at the sensors cuts the arms below the shoulder, the legs below the
// hip and the feet above the sole (docs/models.md, docs/estimation.md).
#include <string>
#include <vector>

#include "hierarch/model/urdf_model_builder.hpp"
#include "support/test_models.hpp"

namespace hierarch::test {

inline const std::vector<std::string>& humanoidSensorJoints() {
  static const std::vector<std::string> joints = {"l_arm_ft_joint", "r_arm_ft_joint",
                                                  "l_leg_ft_joint", "r_leg_ft_joint",
                                                  "l_foot_ft_joint", "r_foot_ft_joint"};
  return joints;
}

/// humanoid32, split at its sensors (`split`) or merged (the default loader).
inline Model humanoidWithSensors(bool split) {
  UrdfModelOptions options;
  if (split) options.sensor_joints = humanoidSensorJoints();
  return buildModelFromUrdfFile(projectModel("humanoid32"), options);
}

}  // namespace hierarch::test
