#pragma once
// The `frames:` list of a controller configuration (docs/config.md, "Frames"):
// named frames on the model's links, added before the tasks and constraints
// resolve frame names,
//
//   frames:
//     - {name: l_sole, parent: L_ANKLE_P_S, xyz: [0.0, 0.0, -0.1], rpy: [0, 0, 0]}
#include "hierarch/config/config_node.hpp"
#include "hierarch/model/model.hpp"

namespace hierarch {

/// Adds every frame of config's `frames:` (none without the key). Throws
/// ConfigError "file:line: frame 'name': key 'parent': ..." for an unknown
/// parent, a name the model already has, a missing or unknown key, or xyz /
/// rpy that are not 3 finite numbers.
void addDeclaredFrames(Model& model, const ConfigNode& config);

}  // namespace hierarch
