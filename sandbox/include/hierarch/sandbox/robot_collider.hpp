#pragma once
// A scenario's `robot_colliders:` list (docs/sandbox.md): collision
// primitives attached to the robot's Bullet links in addition to (or instead
// of) the URDF's own <collision> geometry — for models whose collision
// geometry is meshes only (iCub), which the sandbox skips.
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/spatial/transform.hpp"

namespace hierarch::sandbox {

struct RobotColliderSpec {
  enum class Type { Box, Sphere, Cylinder };
  std::string frame;              ///< A URDF link of the robot (a frame of the model); the collider rides on it.
  Type type = Type::Box;
  Vector3 size = Vector3::Zero(); ///< Box: full extents (m).
  double radius = 0.0;            ///< Sphere, cylinder (m).
  double length = 0.0;            ///< Cylinder, along the collider's z (m).
  Transform pose;                 ///< The primitive's centre and axes in the frame.
  ConfigNode node;                ///< Its YAML entry, for errors found later (unknown frame).
};

/// Reads `robot_colliders:` of a scenario root (empty when absent). Throws
/// ConfigError "file:line: robot collider #k: ..." on any mistake.
std::vector<RobotColliderSpec> parseRobotColliders(const ConfigNode& root);

}  // namespace hierarch::sandbox
