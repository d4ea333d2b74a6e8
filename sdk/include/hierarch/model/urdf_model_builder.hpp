#pragma once
// Builds a Model from a URDF description (parsed by urdfdom).
#include <string>
#include <vector>

#include "hierarch/model/model.hpp"
#include "hierarch/model/model_error.hpp"

namespace hierarch {

/// The deepest chain of links (root to leaf) a URDF may have: the builder
/// walks the tree recursively (256 levels stay within the stack even in a sanitizer build), and real robots are a few tens deep.
constexpr int kMaxTreeDepth = 256;

struct UrdfModelOptions {
  enum class Base { Auto, Fixed, Floating };
  /// Auto: fixed when the root link is called "world", floating otherwise.
  Base base = Base::Auto;
  /// Fixed joints kept as joints (F/T sensor joints): the child link of each
  /// starts a body of its own, attached by a zero-DoF JointType::Fixed joint,
  /// instead of being merged into the parent body. Each side keeps its own
  /// inertia, so the model can be cut at the joint; kinematics and dynamics
  /// are those of the merged model. Every name must be a fixed joint of the
  /// URDF (ModelError otherwise).
  std::vector<std::string> sensor_joints;
  /// URDF <mimic> joints (a joint driven by another, q = multiplier q_other +
  /// offset, e.g. the fingers of a gripper). The model has no coupled joints,
  /// so by default (Reject) such a file is refused with a ModelError naming
  /// every mimic joint and the joint it follows; Independent makes each an
  /// independent actuated joint with its own q, v and torque (as Bullet's
  /// URDF importer does), which the application must then drive itself.
  enum class MimicJoints { Reject, Independent };
  MimicJoints mimic_joints = MimicJoints::Reject;
};

/// Throws ModelError naming the file and the link or joint at fault when the
/// file is missing or malformed, an inertia is not physical, or a joint type
/// is not supported (floating and planar joints inside the tree), the file
/// has <mimic> joints (unless options.mimic_joints is Independent), a name
/// in options.sensor_joints is not a fixed joint, the links form a loop (or a
/// link is its own parent), or the tree is deeper than kMaxTreeDepth.
/// A directory or unreadable path is a ModelError too.
Model buildModelFromUrdfFile(const std::string& path, const UrdfModelOptions& options = {});
Model buildModelFromUrdfString(const std::string& xml, const UrdfModelOptions& options = {},
                               const std::string& source_name = "<string>");

}  // namespace hierarch
