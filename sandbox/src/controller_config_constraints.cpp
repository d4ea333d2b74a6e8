#include "hierarch/sandbox/controller_config_constraints.hpp"

namespace hierarch::sandbox {

ConfigNode constraintOfType(const ConfigNode& controller, const std::string& type) {
  const YAML::Node list = controller.yaml()["constraints"];
  if (list.IsSequence())
    for (const YAML::Node& c : list)
      if (c.IsMap() && c["type"].IsScalar() && c["type"].as<std::string>() == type)
        return ConfigNode(c, controller.file(), "constraint");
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
