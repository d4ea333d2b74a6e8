#pragma once
// Reading a constraint's YAML node: frames, contacts and per-joint limits,
// so that every error names file:line, the constraint and the key.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/model.hpp"
#include "hierarch/problem/constraint.hpp"

namespace hierarch::constraints {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The constraint's node, named "constraint '<name>'" in messages (the
/// controller already does so; tests and other callers may not).
inline ConfigNode namedConfig(const ConstraintSetup& setup) {
  if (!setup.config.context().empty()) return setup.config;
  return setup.config.withContext("constraint '" + setup.name + "'");
}

/// Frame index of the frame named by `key` (required).
inline int readFrame(const Model& model, const ConfigNode& config, const std::string& key) {
  const std::string name = config.get<std::string>(key);
  if (!model.hasFrame(name)) {
    std::vector<std::string> names;
    for (const Frame& f : model.frames) names.push_back(f.name);
    config.failAt(key, "model '" + model.name + "' has no frame '" + name + "'" + closestNameSuffix(name, names));
  }
  return model.frameIndex(name);
}

/// The contact called `contact` in the layout; fails at `key` listing the
/// known contact names when it is absent.
inline const ContactVariable& findContact(const VariableLayout& layout, const ConfigNode& config,
                                          const std::string& key, const std::string& contact) {
  const int index = layout.findContact(contact);
  if (index < 0) {
    std::vector<std::string> names;
    std::string known;
    for (const ContactVariable& c : layout.contacts()) {
      names.push_back(c.name);
      known += (known.empty() ? "'" : ", '") + c.name + "'";
    }
    config.failAt(key, "unknown contact '" + contact + "'" + closestNameSuffix(contact, names) +
                           "; known contacts: " + (known.empty() ? "none (declare one with a 'contact' constraint)" : known));
  }
  return layout.contacts()[index];
}

/// `normal: +z | -z` (default +z) of unilateral / friction-cone: the sign of
/// the local z axis along which the environment pushes on the robot.
inline double readNormalSign(const ConfigNode& config) {
  const std::string normal = config.get<std::string>("normal", "+z");
  if (normal == "+z" || normal == "z") return 1.0;
  if (normal == "-z") return -1.0;
  config.failAt("normal", "expected '+z' or '-z', got '" + normal + "'");
  return 1.0;
}

/// A per-actuated-joint limit (nv-sized, in v coordinates; the free flyer's
/// entries stay at `urdf`'s). `key` is optional and may be a positive number
/// (every joint), a list of numActuated positive numbers (the actuated
/// coordinates in velocity order), or a map {joint name: positive number}.
inline VectorX readJointLimits(const Model& model, const ConfigNode& config, const std::string& key,
                               const VectorX& urdf) {
  VectorX out = urdf;
  if (!config.has(key)) return out;
  const int na = model.numActuated();
  const int off = model.actuatedOffset();
  const ConfigNode node = config.child(key);
  if (node.isMap()) {
    for (const auto& [joint, value] : node.entries()) {
      int body = -1;
      for (int b = 0; b < model.numBodies(); ++b)
        if (model.bodies[b].joint_name == joint && model.bodies[b].nv == 1) body = b;
      if (body < 0) {
        std::vector<std::string> names;
        for (const Body& b : model.bodies)
          if (b.nv == 1) names.push_back(b.joint_name);
        config.failAt(key, "model '" + model.name + "' has no joint '" + joint + "'" + closestNameSuffix(joint, names));
      }
      double limit = 0.0;
      try {
        limit = value.yaml().as<double>();
      } catch (const YAML::Exception&) {
        config.failAt(key, "joint '" + joint + "': expected a number");
      }
      if (!(limit > 0.0)) config.failAt(key, "joint '" + joint + "': limits must be positive");
      out[model.bodies[body].idx_v] = limit;
    }
    return out;
  }
  const VectorX values = config.vector(key, na);
  if (!(values.array() > 0.0).all()) config.failAt(key, "limits must be positive");
  out.segment(off, na) = values;
  return out;
}

/// Constraint::describeInequality for rows that bound one joint each, named
/// in row order: "joint '<name>'" (the default text past the list).
inline void describeJointRow(const Constraint& c, const std::vector<std::string>& joints, int row, char* text,
                             std::size_t size) {
  if (row < 0 || row >= static_cast<int>(joints.size())) return c.Constraint::describeInequality(row, text, size);
  std::snprintf(text, size, "joint '%s'", joints[static_cast<std::size_t>(row)].c_str());
}

/// The name of the joint whose velocity coordinate is `v` (one-DoF joints).
inline std::string jointOfVelocity(const Model& model, int v) {
  for (const Body& b : model.bodies)
    if (b.nv == 1 && b.idx_v == v) return b.joint_name;
  return "coordinate " + std::to_string(v);
}

}  // namespace hierarch::constraints
