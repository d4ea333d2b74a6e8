#include "hierarch/problem/declared_frames.hpp"

#include "hierarch/model/add_frame.hpp"
#include "hierarch/model/model_error.hpp"

namespace hierarch {
namespace {

Vector3 finiteVector3(const ConfigNode& entry, const std::string& key) {
  const Eigen::VectorXd x = entry.vector(key, 3, Eigen::VectorXd::Zero(3));
  if (!x.allFinite()) entry.failAt(key, "expected 3 finite numbers");
  return x;
}

}  // namespace

void addDeclaredFrames(Model& model, const ConfigNode& config) {
  for (const ConfigNode& node : config.sequence("frames", "frame")) {
    if (!node.isMap()) node.fail("expected a map {name, parent, xyz, rpy}");
    const std::string name = node.get<std::string>("name");
    const ConfigNode entry = node.withContext("frame '" + name + "'");
    const std::string parent = entry.get<std::string>("parent");
    const Transform offset(rotationFromRollPitchYaw(finiteVector3(entry, "rpy")), finiteVector3(entry, "xyz"));
    entry.checkNoUnknownKeys();
    if (model.hasFrame(name))
      entry.failAt("name", "the model already has a frame '" + name + "' (a URDF link or a frame declared above)");
    try {
      addFrame(model, name, parent, offset);
    } catch (const ModelError& e) {
      const std::string what = e.what();
      const std::size_t at = what.find("unknown parent link");
      entry.failAt("parent", at == std::string::npos ? what : what.substr(at) + " in model '" + model.name + "'");
    }
  }
}

}  // namespace hierarch
