#pragma once
// What a scenario's `scene:` list describes: static planes and boxes, and the
// spring table (a box top on a vertical spring-damper, spring_table.hpp).
#include <string>

#include "hierarch/spatial/transform.hpp"

namespace hierarch::sandbox {

struct SpringTableSpec {
  Vector3 base = Vector3::Zero();  ///< Foot of the prismatic joint (world); the top moves along +z above it.
  double rest_height = 0.4;        ///< Height of the top's centre above `base` when the spring is relaxed (m).
  double initial_height = -1.0;    ///< Start height of the top's centre; < 0: rest_height.
  Vector3 top_size = Vector3(0.4, 0.4, 0.04);  ///< Full extents of the top (m).
  double top_mass = 5.0;           ///< kg
  double stiffness = 2000.0;       ///< N/m
  double damping = 89.0;           ///< N s/m
};

struct SceneObjectSpec {
  enum class Type { Plane, Box, SpringTable };
  Type type = Type::Plane;
  std::string name;
  bool collision = true;  ///< false: a geometric reference only (distances), no contact.
  double friction = 0.8;
  // Plane: n . x = offset, n pointing to the free side (normalised).
  Vector3 normal = Vector3::UnitZ();
  double offset = 0.0;
  // Box: full extents and pose of its centre.
  Vector3 size = Vector3::Ones();
  Transform pose;
  SpringTableSpec table;
  int line = 0;  ///< Where the scenario declared it, for messages.
};

}  // namespace hierarch::sandbox
