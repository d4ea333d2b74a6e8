// parseRobotColliders: a scenario's `robot_colliders:` list (docs/sandbox.md).
#include "hierarch/sandbox/robot_collider.hpp"

#include <Eigen/Geometry>
#include <cstdio>

namespace hierarch::sandbox {
namespace {

double positiveNumber(const ConfigNode& node, const std::string& key) {
  const double x = node.get<double>(key);
  if (!(x > 0.0)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    node.failAt(key, std::string("must be > 0, got ") + buf);
  }
  return x;
}

RobotColliderSpec parseOne(const ConfigNode& entry) {
  if (!entry.isMap()) entry.fail("expected a map {frame, type, size | radius [, length], pose}");
  RobotColliderSpec c;
  c.node = entry;
  c.frame = entry.get<std::string>("frame");
  const std::string type = entry.get<std::string>("type");
  if (type == "box") {
    c.type = RobotColliderSpec::Type::Box;
    c.size = entry.vector("size", 3);
    if (!(c.size.minCoeff() > 0.0)) entry.failAt("size", "every extent must be > 0");
  } else if (type == "sphere") {
    c.type = RobotColliderSpec::Type::Sphere;
    c.radius = positiveNumber(entry, "radius");
  } else if (type == "cylinder") {
    c.type = RobotColliderSpec::Type::Cylinder;
    c.radius = positiveNumber(entry, "radius");
    c.length = positiveNumber(entry, "length");
  } else {
    entry.failAt("type", "unknown collider type '" + type + "'; known: box, sphere, cylinder");
  }
  const Eigen::VectorXd pose = entry.vector("pose", -1, Eigen::VectorXd::Zero(3));
  if (pose.size() != 3 && pose.size() != 7)
    entry.failAt("pose", "expected [x y z] or [x y z qx qy qz qw] (in the frame), got " +
                             std::to_string(pose.size()) + " numbers");
  c.pose.translation = pose.head<3>();
  if (pose.size() == 7) {
    const Eigen::Quaterniond q(pose[6], pose[3], pose[4], pose[5]);
    if (q.norm() < 1e-9) entry.failAt("pose", "the quaternion must not be zero");
    c.pose.rotation = q.normalized().toRotationMatrix();
  }
  entry.checkNoUnknownKeys();
  return c;
}

}  // namespace

std::vector<RobotColliderSpec> parseRobotColliders(const ConfigNode& root) {
  std::vector<RobotColliderSpec> out;
  for (const ConfigNode& entry : root.sequence("robot_colliders", "robot collider")) out.push_back(parseOne(entry));
  return out;
}

}  // namespace hierarch::sandbox
