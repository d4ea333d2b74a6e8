#include "hierarch/estimation/sensor_sub_trees.hpp"

#include "hierarch/model/model_error.hpp"

namespace hierarch {

SensorSubTrees::SensorSubTrees(const Model& model, const std::vector<std::string>& sensor_joints)
    : sub_tree_of_body_(model.bodies.size(), -1), sensor_of_body_(model.bodies.size(), -1) {
  for (const std::string& joint : sensor_joints) {
    int body = -1;
    for (int i = 0; i < model.numBodies(); ++i)
      if (model.bodies[i].joint == JointType::Fixed && model.bodies[i].joint_name == joint) body = i;
    if (body < 0)
      throw ModelError(model.source + ": '" + joint + "' is not a sensor joint of model '" +
                       model.name +
                       "' (a fixed joint loaded with UrdfModelOptions::sensor_joints)");
    if (sensor_of_body_[body] >= 0)
      throw ModelError(model.source + ": sensor joint '" + joint + "' is listed twice");
    sensor_of_body_[body] = static_cast<int>(sensors_.size());
    sensors_.push_back(FtSensor{joint, body, model.bodies[body].parent});
  }
  // Topological order: a body starts a sub-tree (the root, a sensor body) or
  // joins its parent's.
  for (int i = 0; i < model.numBodies(); ++i) {
    const int parent = model.bodies[i].parent;
    if (parent < 0 || sensor_of_body_[i] >= 0) {
      SubTree s;
      s.root = i;
      s.root_sensor = sensor_of_body_[i];
      sub_tree_of_body_[i] = static_cast<int>(sub_trees_.size());
      sub_trees_.push_back(s);
    } else {
      sub_tree_of_body_[i] = sub_tree_of_body_[parent];
    }
    sub_trees_[sub_tree_of_body_[i]].bodies.push_back(i);
  }
  for (int k = 0; k < numSensors(); ++k)
    sub_trees_[sub_tree_of_body_[sensors_[k].parent_body]].leaf_sensors.push_back(k);
}

}  // namespace hierarch
