#pragma once
// Operational frames added to a model after it is built: a named frame rigidly
// attached to an existing frame (a URDF link, or a frame added before) at an
// offset, e.g. a sole frame that the URDF lacks. A controller configuration
// declares them under `frames:` (docs/config.md, "Frames"); build the Data
// (and anything sized from the model) after adding frames.
#include <string>

#include "hierarch/model/model.hpp"

namespace hierarch {

/// Rotation of URDF's roll-pitch-yaw angles: R = Rz(yaw) Ry(pitch) Rx(roll).
Matrix3 rotationFromRollPitchYaw(const Vector3& rpy);

/// Adds frame `name` at `offset` in the frame `parent`; returns its index. It
/// moves with the parent's body (kind FixedLink, no inertia of its own).
/// Throws ModelError naming the model and the frame when `parent` is no frame
/// of the model (with close names) or `name` is taken.
int addFrame(Model& model, const std::string& name, const std::string& parent, const Transform& offset);

}  // namespace hierarch
