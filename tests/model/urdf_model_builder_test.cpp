// URDF -> Model: topology, merged fixed joints, frames, limits, and the errors
// for every kind of bad input.
#include <gtest/gtest.h>

#include "hierarch/model.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

using test::testDataFile;

std::string minimalRobot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

/// The message of the ModelError thrown by building xml, or "" when none.
std::string errorOf(const std::string& xml, UrdfModelOptions options = {}) {
  try {
    buildModelFromUrdfString(xml, options, "bad.urdf");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfModelBuilder, MergesFixedJointsAndKeepsEveryLinkAsFrame) {
  const Model model = buildModelFromUrdfFile(testDataFile("three_link.urdf"));
  EXPECT_EQ(model.base, BaseType::Fixed);  // root link is "world"
  EXPECT_EQ(model.nq, 3);
  EXPECT_EQ(model.nv, 3);
  ASSERT_EQ(model.numBodies(), 4);  // world+base, upper, fore, hand+tool
  EXPECT_EQ(model.numFrames(), 6);
  EXPECT_EQ(model.bodies[0].name, "world");
  EXPECT_DOUBLE_EQ(model.bodies[0].inertia.mass, 2.0);
  const int hand = model.jointBodyIndex("wrist");
  EXPECT_DOUBLE_EQ(model.bodies[hand].inertia.mass, 0.4);
  // The merged tool's CoM moves the body's CoM: (0.3*0.03 + 0.1*0.09)/0.4.
  EXPECT_NEAR(model.bodies[hand].inertia.com.z(), 0.045, 1e-15);
  EXPECT_NEAR(model.totalMass(), 2.0 + 1.5 + 0.8 + 0.3 + 0.1, 1e-15);

  const Frame& tool = model.frames[model.frameIndex("tool")];
  EXPECT_EQ(tool.body, hand);
  EXPECT_EQ(tool.kind, FrameKind::FixedLink);
  EXPECT_NEAR(tool.placement.translation.z(), 0.08, 1e-15);
  EXPECT_NEAR(tool.placement.rotation(1, 0), std::sin(1.0), 1e-15);
  const Frame& base = model.frames[model.frameIndex("base")];
  EXPECT_EQ(base.body, 0);
  EXPECT_NEAR(base.placement.translation.z(), 0.1, 1e-15);
}

TEST(UrdfModelBuilder, ReadsLimitsAndNormalisesAxes) {
  const Model model = buildModelFromUrdfFile(testDataFile("three_link.urdf"));
  const Body& shoulder = model.bodies[model.jointBodyIndex("shoulder")];
  EXPECT_EQ(shoulder.joint, JointType::Revolute);
  EXPECT_DOUBLE_EQ(model.lower_position[shoulder.idx_q], -2.0);
  EXPECT_DOUBLE_EQ(model.upper_position[shoulder.idx_q], 1.5);
  EXPECT_DOUBLE_EQ(model.velocity_limit[shoulder.idx_v], 3.0);
  EXPECT_DOUBLE_EQ(model.effort_limit[shoulder.idx_v], 40.0);
  const Body& slide = model.bodies[model.jointBodyIndex("slide")];
  EXPECT_EQ(slide.joint, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(model.upper_position[slide.idx_q], 0.2);
  const Body& wrist = model.bodies[model.jointBodyIndex("wrist")];
  EXPECT_TRUE(std::isinf(model.lower_position[wrist.idx_q]));  // continuous
  EXPECT_TRUE(std::isinf(model.upper_position[wrist.idx_q]));
  EXPECT_NEAR((wrist.axis - Vector3::UnitZ()).norm(), 0.0, 1e-15);  // "0 0 2" normalised
  EXPECT_EQ(model.velocity_names[wrist.idx_v], "wrist");
}

TEST(UrdfModelBuilder, FloatingBaseHasFreeFlyerCoordinates) {
  const std::string xml = minimalRobot(
      "<link name='pelvis'><inertial><mass value='3'/><inertia ixx='0.1' ixy='0' ixz='0' iyy='0.1' "
      "iyz='0' izz='0.1'/></inertial></link>"
      "<joint name='hip' type='revolute'><parent link='pelvis'/><child link='leg'/><axis xyz='1 0 0'/>"
      "<limit lower='-1' upper='1' effort='10' velocity='2'/></joint>"
      "<link name='leg'><inertial><mass value='1'/><inertia ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' "
      "izz='0.01'/></inertial></link>");
  const Model model = buildModelFromUrdfString(xml);
  EXPECT_EQ(model.base, BaseType::Floating);
  EXPECT_EQ(model.nq, 8);
  EXPECT_EQ(model.nv, 7);
  EXPECT_EQ(model.numActuated(), 1);
  EXPECT_EQ(model.velocity_names[0], "base_vx");
  EXPECT_EQ(model.bodies[1].idx_q, 7);
  EXPECT_EQ(model.bodies[1].idx_v, 6);
  UrdfModelOptions fixed;
  fixed.base = UrdfModelOptions::Base::Fixed;
  EXPECT_EQ(buildModelFromUrdfString(xml, fixed).nv, 1);
}

TEST(UrdfModelBuilder, MissingFileNamesThePath) {
  try {
    buildModelFromUrdfFile("/nonexistent/robot.urdf");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf: cannot open"), std::string::npos) << e.what();
  }
}

TEST(UrdfModelBuilder, MalformedXmlNamesTheFile) {
  const std::string message = errorOf("<robot name='r'><link name='a'>");
  EXPECT_NE(message.find("bad.urdf: not a valid URDF"), std::string::npos) << message;
  EXPECT_NE(errorOf("").find("bad.urdf"), std::string::npos);
}

TEST(UrdfModelBuilder, NonPhysicalInertiasNameTheLink) {
  const std::string negative_mass = errorOf(minimalRobot(
      "<link name='heavy'><inertial><mass value='-1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' "
      "izz='1'/></inertial></link>"));
  EXPECT_NE(negative_mass.find("link 'heavy'"), std::string::npos) << negative_mass;
  EXPECT_NE(negative_mass.find("mass"), std::string::npos) << negative_mass;

  const std::string triangle = errorOf(minimalRobot(
      "<link name='thin'><inertial><mass value='1'/><inertia ixx='0.1' ixy='0' ixz='0' iyy='0.1' iyz='0' "
      "izz='0.5'/></inertial></link>"));
  EXPECT_NE(triangle.find("link 'thin'"), std::string::npos) << triangle;
  EXPECT_NE(triangle.find("triangle"), std::string::npos) << triangle;

  const std::string indefinite = errorOf(minimalRobot(
      "<link name='odd'><inertial><mass value='1'/><inertia ixx='0.1' ixy='0.5' ixz='0' iyy='0.1' iyz='0' "
      "izz='0.1'/></inertial></link>"));
  EXPECT_NE(indefinite.find("link 'odd'"), std::string::npos) << indefinite;
  EXPECT_NE(indefinite.find("positive semi-definite"), std::string::npos) << indefinite;
}

TEST(UrdfModelBuilder, UnsupportedJointTypesNameTheJoint) {
  const std::string link_a = "<link name='a'/>", link_b = "<link name='b'/>";
  for (const std::string type : {"floating", "planar"}) {
    const std::string message = errorOf(minimalRobot(
        link_a + link_b + "<joint name='loose' type='" + type + "'><parent link='a'/><child link='b'/></joint>"));
    EXPECT_NE(message.find("joint 'loose'"), std::string::npos) << message;
    EXPECT_NE(message.find("not supported"), std::string::npos) << message;
  }
  const std::string unknown = errorOf(
      minimalRobot(link_a + link_b + "<joint name='odd' type='spiral'><parent link='a'/><child link='b'/></joint>"));
  EXPECT_NE(unknown.find("bad.urdf"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("odd"), std::string::npos) << unknown;
}

TEST(UrdfModelBuilder, BadJointDataNamesTheJoint) {
  const std::string links = "<link name='a'/><link name='b'><inertial><mass value='1'/><inertia ixx='1' ixy='0' "
                            "ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>";
  const std::string zero_axis = errorOf(minimalRobot(
      links + "<joint name='j0' type='continuous'><parent link='a'/><child link='b'/><axis xyz='0 0 0'/></joint>"));
  EXPECT_NE(zero_axis.find("joint 'j0'"), std::string::npos) << zero_axis;
  const std::string inverted = errorOf(minimalRobot(
      links + "<joint name='j1' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
              "<limit lower='1' upper='-1' effort='1' velocity='1'/></joint>"));
  EXPECT_NE(inverted.find("joint 'j1'"), std::string::npos) << inverted;
  EXPECT_NE(inverted.find("lower limit"), std::string::npos) << inverted;
}

TEST(UrdfModelBuilder, WorldRootCannotFloat) {
  UrdfModelOptions floating;
  floating.base = UrdfModelOptions::Base::Floating;
  try {
    buildModelFromUrdfFile(testDataFile("three_link.urdf"), floating);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'world'"), std::string::npos) << e.what();
  }
}

TEST(UrdfModelBuilder, UnknownFrameAndJointSuggestTheClosestName) {
  const Model model = buildModelFromUrdfFile(testDataFile("three_link.urdf"));
  try {
    model.frameIndex("tol");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown frame 'tol'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'tool'"), std::string::npos) << m;
  }
  EXPECT_THROW(model.jointBodyIndex("elbow"), ModelError);
  EXPECT_FALSE(model.hasFrame("tol"));
  EXPECT_TRUE(model.hasFrame("tool"));
}

// A loop or a self-parented link used to recurse until the stack overflowed.
std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name='" + name + "' type='revolute'><parent link='" + parent + "'/><child link='" + child +
         "'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
}

TEST(UrdfModelBuilder, ALinkThatIsItsOwnParentNamesTheJointAndTheLink) {
  const std::string message = errorOf(minimalRobot("<link name='base'/><link name='a'/>" + joint("j1", "base", "a") +
                                                   joint("spin", "a", "a")));
  EXPECT_NE(message.find("bad.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("'a'"), std::string::npos) << message;
  EXPECT_NE(message.find("own parent"), std::string::npos) << message;
}

TEST(UrdfModelBuilder, AKinematicLoopNamesTheLinkReachedTwice) {
  // base -> a -> b -> c -> a: a URDF describes trees only.
  const std::string message =
      errorOf(minimalRobot("<link name='base'/><link name='a'/><link name='b'/><link name='c'/>" +
                           joint("j1", "base", "a") + joint("j2", "a", "b") + joint("j3", "b", "c") +
                           joint("back", "c", "a")));
  EXPECT_NE(message.find("bad.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("loop"), std::string::npos) << message;
  EXPECT_NE(message.find("'a'"), std::string::npos) << message;
}

TEST(UrdfModelBuilder, AChainDeeperThanTheMaximumIsRefused) {
  std::string links = "<link name='l0'/>", joints;
  for (int i = 1; i <= kMaxTreeDepth + 1; ++i) {
    links += "<link name='l" + std::to_string(i) + "'/>";
    joints += joint("j" + std::to_string(i), "l" + std::to_string(i - 1), "l" + std::to_string(i));
  }
  const std::string message = errorOf(minimalRobot(links + joints));
  const std::string expected = "bad.urdf: link 'l" + std::to_string(kMaxTreeDepth) + "' is more than " +
                               std::to_string(kMaxTreeDepth) + " joints deep";
  EXPECT_NE(message.find(expected), std::string::npos) << message;
}

TEST(UrdfModelBuilder, ADirectoryIsNamedAsSuch) {
  try {
    buildModelFromUrdfFile(HIERARCH_TEST_DATA_DIR);
    FAIL() << "a directory loaded as a URDF";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), std::string(HIERARCH_TEST_DATA_DIR) + ": is a directory, not a URDF file");
  }
}

}  // namespace
}  // namespace hierarch
