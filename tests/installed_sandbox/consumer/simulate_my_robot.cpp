// simulate_my_robot URDF: the robot of URDF in the sandbox's Bullet world,
// without torques for 0.2 s under gravity; prints how far its joints fell.
// Exit code 0 when the joints moved and stayed finite.
#include <cstdio>

#include "hierarch/model.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: simulate_my_robot URDF\n");
    return 2;
  }
  const hierarch::Model model = hierarch::buildModelFromUrdfFile(argv[1]);
  hierarch::sandbox::SimulationWorld world(model, argv[1], hierarch::sandbox::SimulationOptions{});
  hierarch::RobotState state;
  state.q = hierarch::neutralConfiguration(model);
  state.v = hierarch::VectorX::Zero(model.nv);
  world.setRobotState(state);
  world.setTorques(hierarch::VectorX::Zero(model.numActuated()));
  for (int k = 0; k < 200; ++k) world.step();
  world.readRobotState(state);
  const double moved = (state.q - hierarch::neutralConfiguration(model)).norm();
  std::printf("%s: %d joints, |q - q0| = %.6g after %.3f s\n", model.name.c_str(), model.nv, moved, world.time());
  return moved > 0.0 && state.q.allFinite() ? 0 : 1;
}
