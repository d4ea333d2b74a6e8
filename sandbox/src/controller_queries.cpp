#include "hierarch/sandbox/controller_queries.hpp"

#include <cstring>

namespace hierarch::sandbox {

std::string taskKey(const Controller& controller, const std::string& task, const std::string& key) {
  const int i = controller.taskIndex(task);
  if (i < 0) return "";
  const ConfigNode& c = controller.taskConfig(i);
  return c.has(key) && c.child(key).isScalar() ? c.get<std::string>(key) : std::string();
}

std::string firstCartesianFrame(const Controller& controller) {
  for (int i = 0; i < controller.numTasks(); ++i) {
    const ConfigNode& c = controller.taskConfig(i);
    if (c.get<std::string>("type", "") == "cartesian" && c.has("frame")) return c.get<std::string>("frame");
  }
  return "";
}

ConfigNode constraintOfType(const Controller& controller, const std::string& type) {
  for (int i = 0; i < controller.numConstraints(); ++i)
    if (controller.constraintConfig(i).get<std::string>("type", "") == type) return controller.constraintConfig(i);
  return ConfigNode();
}

VectorX jointBounds(const Model& model, const VectorX& urdf_values, const ConfigNode& constraint) {
  const int na = model.numActuated(), off = model.actuatedOffset();
  VectorX out = urdf_values.segment(off, na);
  if (!constraint.valid() || !constraint.has("limit")) return out;
  const YAML::Node limit = constraint.yaml()["limit"];
  if (limit.IsScalar()) {
    out.setConstant(limit.as<double>());
  } else if (limit.IsSequence()) {
    for (int k = 0; k < na && k < static_cast<int>(limit.size()); ++k) out[k] = limit[k].as<double>();
  } else if (limit.IsMap()) {
    for (const auto& kv : limit) {
      const int body = model.jointBodyIndex(kv.first.as<std::string>());
      out[model.bodies[body].idx_v - off] = kv.second.as<double>();
    }
  }
  return out;
}

}  // namespace hierarch::sandbox
