// SimulationWorld::addRobotCollider (a scenario's `robot_colliders:`): a
// primitive attached to the Bullet link of a frame, at a pose in that frame,
// is where the pose puts it. A free-floating 2 kg block whose only collider
// is the added primitive, dropped from rest with the primitive's bottom on a
// floor, settles for 0.5 s under gravity: it rests at the height the pose and
// the size give (not on the floor, not through it), level, its CoP (Bullet's
// contact points) below its centre of mass. The block's frame `sole` (a
// massless link on a fixed joint, as iCub's l_sole) is 0.2 m below and
// (0.1, 0.05) m beside the block's origin and centre of mass.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "hierarch/model.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch {
namespace {

using sandbox::RobotColliderSpec;
using sandbox::SceneObjectSpec;
using sandbox::SimulationOptions;
using sandbox::SimulationWorld;

// `extra` goes into the block's own link (URDF collision geometry).
// A file of this test's own: ctest runs the tests of this binary as parallel
// processes, and one shared name let a test read another's block (seen: the
// sphere missing, the block fallen over).
std::string blockUrdf(const std::string& extra) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("hierarch_collider_block_" + test + "_" + std::to_string(getpid()) + ".urdf");
  std::ofstream(path) << R"(<robot name="block">
  <link name="block">
    <inertial><mass value="2"/><inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
    )" << extra << R"(
  </link>
  <joint name="sole_joint" type="fixed">
    <origin xyz="0.1 0.05 -0.2"/>
    <parent link="block"/><child link="sole"/>
  </joint>
  <link name="sole"/>
</robot>
)";
  return path.string();
}

struct Rest {
  double base_z = 0.0, tilt = 0.0, force = 0.0;
  Vector3 cop = Vector3::Zero();
  int contact_link = -2, frame_link = -2;
};

/// Starts the block at rest at height z0 (level) and settles it for 0.5 s.
Rest settle(const std::string& urdf, const std::vector<RobotColliderSpec>& colliders, double z0) {
  UrdfModelOptions options;
  options.base = UrdfModelOptions::Base::Floating;
  const Model model = buildModelFromUrdfFile(urdf, options);
  SimulationWorld world(model, urdf, SimulationOptions{});
  for (const RobotColliderSpec& c : colliders) world.addRobotCollider(c);
  SceneObjectSpec floor;
  floor.name = "floor";
  floor.type = SceneObjectSpec::Type::Plane;
  world.addObject(floor);
  RobotState state;
  state.q = neutralConfiguration(model);
  state.q[2] = z0;
  state.v = VectorX::Zero(model.nv);
  world.setRobotState(state);
  for (int k = 0; k < 500; ++k) world.step();
  world.readRobotState(state);
  Rest r;
  r.base_z = state.q[2];
  r.tilt = 2 * std::asin(std::min(1.0, state.q.segment<2>(3).norm()));  // rotation angle away from vertical axes
  r.frame_link = world.robotLink(colliders.front().frame);
  r.contact_link = world.robotContactLink(colliders.front().frame);
  r.force = world.linkCenterOfPressure(r.contact_link, r.cop);
  return r;
}

RobotColliderSpec box(const std::string& frame, const Vector3& size, const Vector3& at) {
  RobotColliderSpec s;
  s.frame = frame;
  s.type = RobotColliderSpec::Type::Box;
  s.size = size;
  s.pose.translation = at;
  return s;
}

// A 0.2 x 0.1 x 0.02 box centred 3 cm below `sole` and (-0.1, -0.05) beside
// it, i.e. below the centre of mass: its bottom is 0.24 m below the origin.
TEST(SandboxRobotColliders, ABoxOnAFrameHoldsTheBodyWhereStated) {
  const Rest r = settle(blockUrdf(""), {box("sole", Vector3(0.2, 0.1, 0.02), Vector3(-0.1, -0.05, -0.03))}, 0.24);
  EXPECT_EQ(r.contact_link, r.frame_link);  // the massless frame link carries the contacts
  EXPECT_NEAR(r.base_z, 0.24, 1e-3);
  EXPECT_LT(r.tilt, 1e-3);
  EXPECT_NEAR(r.force, 2 * 9.81, 0.05);
  EXPECT_NEAR(r.cop.x(), 0.0, 2e-3);
  EXPECT_NEAR(r.cop.y(), 0.0, 2e-3);
  EXPECT_NEAR(r.cop.z(), 0.0, 1e-3);
}

// The pose's rotation: 90 deg about x turns the box's 0.04 m side vertical
// (half-height 0.02 m, where unturned it would stand on its 0.1 m side).
TEST(SandboxRobotColliders, ThePoseRotationTurnsTheShape) {
  RobotColliderSpec turned = box("sole", Vector3(0.2, 0.04, 0.1), Vector3(-0.1, -0.05, -0.03));
  turned.pose.rotation = Eigen::AngleAxisd(M_PI / 2, Vector3::UnitX()).toRotationMatrix();
  const Rest r = settle(blockUrdf(""), {turned}, 0.25);
  EXPECT_NEAR(r.base_z, 0.25, 1e-3);  // 0.2 + 0.03 + 0.02
  EXPECT_LT(r.tilt, 1e-3);
  EXPECT_NEAR(r.cop.x(), 0.0, 2e-3);
  EXPECT_NEAR(r.cop.y(), 0.0, 2e-3);
}

// On a link that has URDF colliders (here the block, the base) the primitive
// joins them: a sphere of the URDF at x = +0.15 and an added box under
// x in [-0.25, -0.05] hold the block level between them; either alone could
// not (its centre of mass is beyond the box's edge and beside the sphere).
TEST(SandboxRobotColliders, APrimitiveJoinsTheLinksOwnColliders) {
  const std::string urdf =
      blockUrdf(R"(<collision><origin xyz="0.15 0 -0.2"/><geometry><sphere radius="0.02"/></geometry></collision>)");
  const Rest r = settle(urdf, {box("block", Vector3(0.2, 0.1, 0.02), Vector3(-0.15, 0, -0.21))}, 0.22);
  EXPECT_EQ(r.contact_link, -1);  // the base
  EXPECT_NEAR(r.base_z, 0.22, 1e-3);
  EXPECT_LT(r.tilt, 2e-3);
  EXPECT_NEAR(r.force, 2 * 9.81, 0.05);
  EXPECT_NEAR(r.cop.x(), 0.0, 5e-3);  // between the box and the sphere, below the centre of mass
}

TEST(SandboxRobotColliders, AnUnknownFrameIsAModelError) {
  const std::string urdf = blockUrdf("");
  UrdfModelOptions options;
  options.base = UrdfModelOptions::Base::Floating;
  const Model model = buildModelFromUrdfFile(urdf, options);
  SimulationWorld world(model, urdf, SimulationOptions{});
  EXPECT_THROW(world.addRobotCollider(box("sol", Vector3(0.1, 0.1, 0.1), Vector3::Zero())), ModelError);
}

}  // namespace
}  // namespace hierarch
