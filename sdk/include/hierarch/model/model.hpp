#pragma once
// The immutable rigid-body model: kinematic tree of bodies, operational frames
// and limits. Everything an algorithm writes lives in Data (data.hpp).
//
// Conventions (docs/conventions.md):
// - Bodies are stored in topological order: parent index < child index, body 0
//   is the root. Fixed joints are merged: a body is a set of URDF links rigidly
//   attached to each other; every URDF link stays available as a Frame. A fixed
//   joint named in UrdfModelOptions::sensor_joints is kept instead: its child
//   link starts a body of its own, attached by a JointType::Fixed joint (no
//   coordinate), so that the model can be cut there (F/T sensors).
// - Body frame = URDF frame of the body's first link = its joint frame.
// - Floating base: q = [p (3), quaternion x y z w (4), joints], v = [v_b (3),
//   w_b (3), joint rates], where v_b is the velocity of the base origin and w_b
//   the angular velocity, both expressed in the BASE frame (body twist). The
//   generalised force dual to (v_b, w_b) is the base wrench in the base frame.
// - Fixed base: q = joints, v = joint rates; the root body is the world-fixed
//   root link at the identity pose.
#include <limits>
#include <string>
#include <vector>

#include "hierarch/spatial/spatial_inertia.hpp"

namespace hierarch {

/// Fixed: a zero-DoF joint between two bodies (a kept fixed joint, see
/// UrdfModelOptions::sensor_joints); nq = nv = 0.
enum class JointType { Root, FreeFlyer, Revolute, Prismatic, Fixed };

enum class BaseType { Fixed, Floating };

/// A body of the tree with the joint that connects it to its parent.
struct Body {
  std::string name;        ///< URDF name of the body's first link.
  std::string joint_name;  ///< URDF joint name; "root_joint" for the root.
  int parent = -1;         ///< Parent body index, -1 for the root.
  JointType joint = JointType::Root;
  Transform placement;     ///< Joint frame in the parent body frame at q = 0.
  Vector3 axis = Vector3::UnitZ();  ///< Joint axis in the body frame (unit).
  int idx_q = 0, idx_v = 0;  ///< First coordinate of this joint in q and in v.
  int nq = 0, nv = 0;        ///< Coordinates of this joint.
  SpatialInertia inertia;    ///< Lumped inertia of the body's links, body frame.
  std::vector<int> children;
};

enum class FrameKind { Body, FixedLink };

/// An operational frame: one per URDF link, plus those addFrame adds (add_frame.hpp).
struct Frame {
  std::string name;
  int body = 0;             ///< Body the frame is attached to.
  Transform placement;      ///< Frame pose in the body frame.
  FrameKind kind = FrameKind::Body;
  SpatialInertia link_inertia;  ///< The URDF link's own inertia, frame axes.
};

class Model {
 public:
  std::string name;
  std::string source;  ///< Where the model came from (a file path or "<string>").
  BaseType base = BaseType::Fixed;
  int nq = 0;
  int nv = 0;
  Vector3 gravity = Vector3(0.0, 0.0, -9.81);

  std::vector<Body> bodies;
  std::vector<Frame> frames;

  /// Limits, in q (position) and v (velocity, effort) coordinates. Unlimited
  /// entries (continuous joints, the floating base) are +-infinity.
  VectorX lower_position, upper_position;
  VectorX velocity_limit, effort_limit;

  /// Name of the velocity coordinate k ("base_vx" ... for the free flyer).
  std::vector<std::string> velocity_names;

  int numBodies() const { return static_cast<int>(bodies.size()); }
  int numFrames() const { return static_cast<int>(frames.size()); }
  /// Actuated velocity coordinates: nv minus the 6 of a floating base.
  int numActuated() const { return base == BaseType::Floating ? nv - 6 : nv; }
  /// First actuated velocity coordinate.
  int actuatedOffset() const { return base == BaseType::Floating ? 6 : 0; }

  bool hasFrame(const std::string& frame_name) const;
  /// Index of a frame; throws ModelError naming the model and listing close names.
  int frameIndex(const std::string& frame_name) const;
  /// Body index of the body whose joint is `joint_name`; throws ModelError.
  int jointBodyIndex(const std::string& joint_name) const;

  double totalMass() const;
};

}  // namespace hierarch
