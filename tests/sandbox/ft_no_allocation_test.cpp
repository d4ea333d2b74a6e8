// SimulationWorld::step with six F/T sensors (the simulated sensors of
// docs/estimation.md §5, updated every step) and a contact on a sensor's
// sub-tree does not touch the heap once the contact is established.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/humanoid_sensors.hpp"
#include "hierarch/model.hpp"
#include "hierarch/sandbox/simulation_world.hpp"
#include "support/allocation_counter.hpp"

namespace hierarch {
namespace {

TEST(FtNoAllocation, SteppingWithSensorsAndAContactIsAllocationFree) {
  UrdfModelOptions options;
  options.base = UrdfModelOptions::Base::Fixed;
  options.sensor_joints = test::humanoidSensorJoints();
  const Model model = buildModelFromUrdfFile(test::projectModel("humanoid32"), options);
  Data data(model);
  sandbox::SimulationWorld world(model, test::projectModel("humanoid32"), sandbox::SimulationOptions{});
  for (const std::string& j : test::humanoidSensorJoints()) world.addFtSensor(j);
  RobotState state;
  state.q = neutralConfiguration(model);
  state.v = VectorX::Zero(model.nv);
  state.q[model.bodies[model.jointBodyIndex("r_elbow")].idx_q] = M_PI / 2;  // forearm forward, level
  world.setRobotState(state);
  // A box 1 mm below the forearm (as in ft_sensing_test).
  forwardKinematics(model, data, state.q);
  sandbox::SceneObjectSpec box;
  box.type = sandbox::SceneObjectSpec::Type::Box;
  box.name = "box";
  box.size = Vector3(0.02, 0.08, 0.04);
  box.pose = Transform(Matrix3::Identity(), data.oMf[model.frameIndex("r_forearm")].translation -
                                                Vector3(0, 0, 0.022 + 0.001 + box.size.z() / 2));
  world.addObject(box);
  // Joint PD about the start (the elbow's target 0.2 rad lower: the forearm
  // comes down on the box and presses) plus the SDK's gravity torques.
  VectorX target = state.q;
  target[model.bodies[model.jointBodyIndex("r_elbow")].idx_q] -= 0.2;
  const VectorX inertia = crba(model, data, state.q).diagonal();
  const VectorX zero = VectorX::Zero(model.nv);
  VectorX tau(model.nv);
  const double omega = 30.0;
  const auto control_and_step = [&] {
    world.readRobotState(state);
    tau = rnea(model, data, state.q, zero, zero);
    tau.array() += inertia.array() * (omega * omega * (target - state.q).array() - 2 * omega * state.v.array());
    world.setTorques(tau);
    world.step();
  };
  for (int i = 0; i < 500; ++i) control_and_step();
  ASSERT_GT(world.robotContactPoints(), 0) << "the forearm should press on the box";
  test::startCountingAllocations();
  double sink = 0.0;
  for (int i = 0; i < 200; ++i) {
    control_and_step();
    for (int k = 0; k < world.numFtSensors(); ++k) sink += world.ftReading(k).sum();
  }
  EXPECT_EQ(test::stopCountingAllocations(), 0);
  EXPECT_GT(world.robotContactPoints(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace hierarch

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
