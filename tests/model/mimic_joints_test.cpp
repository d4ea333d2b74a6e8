// URDF <mimic> joints: refused at load with every mimic joint named, unless
// the options make them independent joints (then each has its own coordinate).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

const char* const kGripper = R"(<robot name="gripper">
  <link name="world"/>
  <link name="palm"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger_a"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger_b"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="fix" type="fixed"><parent link="world"/><child link="palm"/></joint>
  <joint name="a" type="prismatic"><parent link="palm"/><child link="finger_a"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="1"/></joint>
  <joint name="b" type="prismatic"><parent link="palm"/><child link="finger_b"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="1"/><mimic joint="a" multiplier="2" offset="0.1"/></joint>
</robot>)";

std::string errorOf(const std::string& xml, const UrdfModelOptions& options = {}) {
  try {
    buildModelFromUrdfString(xml, options, "gripper.urdf");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(MimicJoints, AreRefusedAtLoadNamingTheJointAndItsSource) {
  const std::string error = errorOf(kGripper);
  EXPECT_NE(error.find("gripper.urdf: 1 mimic joint ('b' mimics 'a' (multiplier 2, offset 0.1))"), std::string::npos)
      << error;
  EXPECT_NE(error.find("mimic_joints: independent"), std::string::npos) << error;
}

TEST(MimicJoints, BecomeIndependentJointsOnlyWhenAsked) {
  UrdfModelOptions options;
  options.mimic_joints = UrdfModelOptions::MimicJoints::Independent;
  const Model model = buildModelFromUrdfString(kGripper, options, "gripper.urdf");
  EXPECT_EQ(model.nv, 2);
  EXPECT_EQ(model.numActuated(), 2);
  EXPECT_EQ(model.velocity_names, (std::vector<std::string>{"a", "b"}));
}

TEST(MimicJoints, JvrcFingersAreListedWhenThePublicModelIsPresent) {
  const std::string jvrc = test::sharedModelsDir() + "/jvrc1/model.urdf";
  if (!std::filesystem::exists(jvrc)) GTEST_SKIP() << jvrc << " absent";
  std::string error;
  try {
    buildModelFromUrdfFile(jvrc);
  } catch (const ModelError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("10 mimic joints"), std::string::npos) << error;
  EXPECT_NE(error.find("'R_LTHUMB' mimics 'R_UTHUMB' (multiplier 2, offset 0)"), std::string::npos) << error;
}

TEST(MimicJoints, AControllerConfigChoosesThePolicy) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hierarch_mimic_test";
  std::filesystem::create_directories(dir);
  const std::string urdf = (dir / "gripper.urdf").string();
  FILE* f = std::fopen(urdf.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(kGripper, f);
  std::fclose(f);
  const std::string tail = "tasks: [{name: posture, type: posture}]\nsolver: {type: weighted}\n";
  std::string error;
  try {
    Controller::fromConfig(ConfigNode::loadString("robot: {urdf: " + urdf + "}\n" + tail, "g.yaml"));
  } catch (const ConfigError& e) {
    error = e.what();
  }
  EXPECT_EQ(error.rfind("g.yaml:1: robot: key 'urdf': " + urdf + ": 1 mimic joint ('b' mimics 'a'", 0), 0u) << error;
  const auto controller = Controller::fromConfig(
      ConfigNode::loadString("robot: {urdf: " + urdf + ", mimic_joints: independent}\n" + tail, "g.yaml"));
  EXPECT_EQ(controller->model().nv, 2);
  try {
    Controller::fromConfig(ConfigNode::loadString("robot: {urdf: " + urdf + ", mimic_joints: coupled}\n" + tail, "g.yaml"));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "g.yaml:1: robot: key 'mimic_joints': expected 'reject' or 'independent', got 'coupled'");
  }
}

}  // namespace
}  // namespace hierarch
