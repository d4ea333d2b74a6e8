#pragma once
// The partition of a kinematic tree into sub-trees by its six-axis
// force/torque (F/T) sensors (Fumagalli et al. 2012; Nori et al. 2015, §3.2).
//
// A sensor sits on a kept fixed joint (UrdfModelOptions::sensor_joints): a
// JointType::Fixed body whose parent side and child side are distinct bodies.
// Cutting the tree at every sensor leaves sub-trees, each a free body system
// on which the sensors act as known external wrenches.
#include <string>
#include <vector>

#include "hierarch/model/model.hpp"

namespace hierarch {

/// One F/T sensor. Its frame is the body frame of `body` (the URDF frame of
/// the fixed joint's child link). Its reading is the wrench [force; moment
/// about the sensor frame origin] that the parent side exerts on the child
/// side, in sensor-frame axes (the joint wrench an RNEA transmits to `body`).
struct FtSensor {
  std::string joint;     ///< Name of the sensor's fixed joint.
  int body = -1;         ///< Child-side body (first body of the child sub-tree).
  int parent_body = -1;  ///< Parent-side body.
};

/// A connected part of the tree once cut at the sensors.
struct SubTree {
  int root = 0;               ///< Root body: the model root or a sensor's child body.
  int root_sensor = -1;       ///< Sensor whose child body is `root`; -1 for the model root.
  std::vector<int> bodies;    ///< Bodies, in topological order (root first).
  std::vector<int> leaf_sensors;  ///< Sensors whose parent body is in this sub-tree.
};

class SensorSubTrees {
 public:
  /// Throws ModelError naming the joint when a name is not a JointType::Fixed
  /// joint of the model (load the URDF with the joint in sensor_joints) or is
  /// listed twice.
  SensorSubTrees(const Model& model, const std::vector<std::string>& sensor_joints);

  const std::vector<FtSensor>& sensors() const { return sensors_; }
  const std::vector<SubTree>& subTrees() const { return sub_trees_; }
  int numSensors() const { return static_cast<int>(sensors_.size()); }
  int numSubTrees() const { return static_cast<int>(sub_trees_.size()); }
  /// Sub-tree index of a body.
  int subTreeOfBody(int body) const { return sub_tree_of_body_[body]; }
  /// Sensor index of a sensor body, -1 for any other body.
  int sensorOfBody(int body) const { return sensor_of_body_[body]; }

 private:
  std::vector<FtSensor> sensors_;
  std::vector<SubTree> sub_trees_;
  std::vector<int> sub_tree_of_body_;
  std::vector<int> sensor_of_body_;
};

}  // namespace hierarch
