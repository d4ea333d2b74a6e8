#pragma once
// What the sandbox asks the controller about its configuration (never the
// YAML file again): a task's key (its `frame`), the frame of the
// first Cartesian task, a constraint's YAML by type, and the per-joint bounds
// a limits constraint sets over the URDF's.
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/model/model.hpp"
#include "hierarch/problem/controller.hpp"

namespace hierarch::sandbox {

/// The scalar `key` of the task named `task` in its configuration ("" when absent).
std::string taskKey(const Controller& controller, const std::string& task, const std::string& key);
/// The `frame` of the first task of type cartesian ("" when none).
std::string firstCartesianFrame(const Controller& controller);
/// The configuration of the first constraint of `type` (an invalid node when none).
ConfigNode constraintOfType(const Controller& controller, const std::string& type);
/// Per actuated joint: the URDF value, replaced by a constraint's `limit`
/// override (a number, a list per actuated joint, or {joint: value}).
VectorX jointBounds(const Model& model, const VectorX& urdf_values, const ConfigNode& constraint);

}  // namespace hierarch::sandbox
