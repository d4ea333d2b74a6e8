#pragma once
// Where the sandbox's controller inputs read a contact force from. The
// director's `on_contact` conditions and the force tasks' feedback are the
// only inputs of a controller that come from Bullet besides the robot state;
// they read them through this interface, so that a recorded run can be
// replayed without Bullet (ControllerInputTape, ControllerReplay).

namespace hierarch::sandbox {

class NormalForceSource {
 public:
  virtual ~NormalForceSource() = default;
  /// Sum of the normal contact forces (N) between a robot link (>= -1, or
  /// SimulationWorld::kAllLinks) and a scene object during the last step.
  virtual double normalContactForce(int robot_link, int object) const = 0;
};

}  // namespace hierarch::sandbox
