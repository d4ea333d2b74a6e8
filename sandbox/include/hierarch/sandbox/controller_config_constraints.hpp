#pragma once
// What the sandbox reads from a controller configuration's `constraints`
// list: a constraint's node by type, and the per-joint bounds (torque,
// velocity) a limits constraint sets over the URDF's.
#include <string>

#include "hierarch/config/config_node.hpp"
#include "hierarch/model/model.hpp"

namespace hierarch::sandbox {

/// The first constraint node of `type` (an invalid node when absent).
ConfigNode constraintOfType(const ConfigNode& controller, const std::string& type);

/// Per actuated joint: the URDF value, replaced by a constraint's `limit`
/// override (a number, a list per actuated joint, or {joint: value}).
VectorX jointBounds(const Model& model, const VectorX& urdf_values, const ConfigNode& constraint);

}  // namespace hierarch::sandbox
