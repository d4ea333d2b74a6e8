#pragma once
// humanoid32 with its F/T sensors in the kinematic chain. In the shipped URDF
// the *_ft links are leaves beside the next joint; here the next joint (and the
// sole) is re-attached to the sensor link, with its origin moved so that every
// link keeps its pose, and the sensor links of the feet and arms get a little
// mass so that both sides of each cut carry inertia.
#include <fstream>
#include <regex>
#include <sstream>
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

inline std::string readTextFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream s;
  s << file.rdbuf();
  return s.str();
}

inline std::string jointBlock(const std::string& xml, const std::string& joint) {
  const std::size_t start = xml.find("<joint name=\"" + joint + "\"");
  const std::size_t end = xml.find("</joint>", start);
  return xml.substr(start, end - start);
}

inline Vector3 originXyz(const std::string& block) {
  std::smatch m;
  std::regex_search(block, m, std::regex("xyz=\"([^ ]+) ([^ ]+) ([^\"]+)\""));
  return Vector3(std::stod(m[1]), std::stod(m[2]), std::stod(m[3]));
}

/// Re-attaches `joint` to `sensor_link`, the child of `sensor_joint` (both
/// origins are pure translations).
inline std::string reattach(std::string xml, const std::string& joint,
                            const std::string& sensor_joint, const std::string& sensor_link) {
  const std::string block = jointBlock(xml, joint);
  const Vector3 p = originXyz(block) - originXyz(jointBlock(xml, sensor_joint));
  std::ostringstream xyz;
  xyz.precision(17);
  xyz << "xyz=\"" << p.x() << " " << p.y() << " " << p.z() << "\"";
  std::string moved = std::regex_replace(block, std::regex("<parent link=\"[^\"]+\"/>"),
                                         "<parent link=\"" + sensor_link + "\"/>");
  moved = std::regex_replace(moved, std::regex("xyz=\"[^\"]+\""), xyz.str());
  xml.replace(xml.find(block), block.size(), moved);
  return xml;
}

inline std::string giveMass(std::string xml, const std::string& link, const std::string& inertial) {
  const std::string empty = "<link name=\"" + link + "\"/>";
  xml.replace(xml.find(empty), empty.size(),
              "<link name=\"" + link + "\">" + inertial + "</link>");
  return xml;
}

inline std::string humanoidWithSensorsInChainXml() {
  std::string xml = readTextFile(projectModel("humanoid32"));
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    xml = reattach(xml, s + "_elbow", s + "_arm_ft_joint", s + "_arm_ft");
    xml = reattach(xml, s + "_hip_yaw", s + "_leg_ft_joint", s + "_leg_ft");
    xml = reattach(xml, s + "_sole_joint", s + "_foot_ft_joint", s + "_foot_ft");
    xml = giveMass(xml, s + "_foot_ft",
                   "<inertial><origin xyz=\"0.03 0.002 -0.02\" rpy=\"0 0 0\"/><mass value=\"0.3\"/>"
                   "<inertia ixx=\"0.0002\" ixy=\"0\" ixz=\"0\" iyy=\"0.0005\" iyz=\"0\" izz=\"0.0006\"/>"
                   "</inertial>");
    xml = giveMass(xml, s + "_arm_ft",
                   "<inertial><origin xyz=\"0.004 0 -0.04\" rpy=\"0 0 0\"/><mass value=\"0.25\"/>"
                   "<inertia ixx=\"0.0001\" ixy=\"0\" ixz=\"0\" iyy=\"0.0001\" iyz=\"0\" izz=\"0.00005\"/>"
                   "</inertial>");
  }
  return xml;
}

inline Model humanoidWithSensorsInChain(bool split) {
  UrdfModelOptions options;
  if (split) options.sensor_joints = humanoidSensorJoints();
  return buildModelFromUrdfString(humanoidWithSensorsInChainXml(), options, "humanoid32_ft");
}

}  // namespace hierarch::test
