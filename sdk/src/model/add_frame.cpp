#include "hierarch/model/add_frame.hpp"

#include <Eigen/Geometry>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/model/model_error.hpp"

namespace hierarch {

Matrix3 rotationFromRollPitchYaw(const Vector3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3::UnitX()))
      .toRotationMatrix();
}

int addFrame(Model& model, const std::string& name, const std::string& parent, const Transform& offset) {
  const std::string where = model.source + ": model '" + model.name + "': frame '" + name + "': ";
  if (name.empty()) throw ModelError(model.source + ": model '" + model.name + "': a frame needs a name");
  if (model.hasFrame(name)) throw ModelError(where + "the model already has a frame of that name (a link or a frame added before)");
  if (!model.hasFrame(parent)) {
    std::vector<std::string> names;
    for (const Frame& f : model.frames) names.push_back(f.name);
    throw ModelError(where + "unknown parent link '" + parent + "'" + closestNameSuffix(parent, names));
  }
  const Frame& on = model.frames[model.frameIndex(parent)];
  Frame frame;
  frame.name = name;
  frame.body = on.body;
  frame.placement = on.placement * offset;
  frame.kind = FrameKind::FixedLink;
  model.frames.push_back(frame);
  return model.numFrames() - 1;
}

}  // namespace hierarch
