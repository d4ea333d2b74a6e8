#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "hierarch/model.hpp"
#include "hierarch/io/json_writer.hpp"
#include "model_options.hpp"

namespace hierarch::cli {

const char* const kModelInfoUsage =
    "hierarch model info URDF [--floating|--fixed] [--frame NAME] [--json]\n"
    "  Default base: fixed when the root link is 'world', floating otherwise.\n"
    "  --frame NAME  also print the pose of frame NAME at the neutral configuration.\n";

namespace {

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::FreeFlyer: return "free-flyer";
    case JointType::Root: return "root";
    case JointType::Fixed: return "fixed";
  }
  return "?";
}

}  // namespace

int runModelInfo(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--floating", "--fixed", "--json"}, {"--frame"});
  UrdfModelOptions options;
  options.base = baseChoice(cl);
  const Model model = buildModelFromUrdfFile(singleUrdf(cl), options);
  Data data(model);
  const VectorX q = neutralConfiguration(model);
  const Vector3 com = centerOfMass(model, data, q);
  const int frame = cl.options.count("--frame") ? model.frameIndex(cl.option("--frame", "")) : -1;

  if (cl.has("--json")) {
    JsonWriter w;
    w.beginObject();
    w.key("name").value(model.name).key("urdf").value(model.source);
    w.key("base").value(model.base == BaseType::Floating ? "floating" : "fixed");
    w.key("nq").value(model.nq).key("nv").value(model.nv).key("actuated").value(model.numActuated());
    w.key("mass").value(model.totalMass());
    w.key("com_neutral").array(com);
    w.key("joints").beginArray();
    for (const Body& b : model.bodies) {
      if (b.nv != 1) continue;
      w.beginObject().key("name").value(b.joint_name).key("type").value(jointTypeName(b.joint));
      w.key("index_q").value(b.idx_q).key("index_v").value(b.idx_v);
      w.key("lower").value(model.lower_position[b.idx_q]).key("upper").value(model.upper_position[b.idx_q]);
      w.key("velocity").value(model.velocity_limit[b.idx_v]).key("effort").value(model.effort_limit[b.idx_v]);
      w.endObject();
    }
    w.endArray();
    w.key("frames").beginArray();
    for (const Frame& f : model.frames) w.value(f.name);
    w.endArray();
    if (frame >= 0) {
      w.key("frame").beginObject().key("name").value(model.frames[frame].name);
      w.key("position").array(data.oMf[frame].translation);
      w.key("quaternion_xyzw").array(Eigen::Quaterniond(data.oMf[frame].rotation).coeffs());
      w.endObject();
    }
    w.endObject();
    std::cout << w.str();
    return 0;
  }

  std::printf("model      %s (%s)\n", model.name.c_str(), model.source.c_str());
  std::printf("base       %s\n", model.base == BaseType::Floating ? "floating (free flyer)" : "fixed");
  std::printf("dof        nq = %d, nv = %d, actuated = %d\n", model.nq, model.nv, model.numActuated());
  std::printf("bodies     %d (fixed joints merged), frames %d\n", model.numBodies(), model.numFrames());
  std::printf("mass       %.6g kg\n", model.totalMass());
  std::printf("CoM        (%.4f, %.4f, %.4f) m at the neutral configuration\n", com.x(), com.y(), com.z());
  std::printf("\n%-24s %-10s %10s %10s %10s %10s\n", "joint", "type", "lower", "upper", "velocity", "effort");
  for (const Body& b : model.bodies) {
    if (b.nv != 1) continue;
    std::printf("%-24s %-10s %10.4g %10.4g %10.4g %10.4g\n", b.joint_name.c_str(), jointTypeName(b.joint),
                model.lower_position[b.idx_q], model.upper_position[b.idx_q], model.velocity_limit[b.idx_v],
                model.effort_limit[b.idx_v]);
  }
  std::printf("\nframes:");
  for (int k = 0; k < model.numFrames(); ++k)
    std::printf("%s%s", k % 6 == 0 ? "\n  " : ", ", model.frames[k].name.c_str());
  std::printf("\n");
  if (frame >= 0) {
    const Transform& pose = data.oMf[frame];
    const Eigen::Quaterniond quat(pose.rotation);
    std::printf("\nframe %s at neutral: position (%.4f, %.4f, %.4f), quaternion xyzw (%.4f, %.4f, %.4f, %.4f)\n",
                model.frames[frame].name.c_str(), pose.translation.x(), pose.translation.y(),
                pose.translation.z(), quat.x(), quat.y(), quat.z(), quat.w());
  }
  return 0;
}

}  // namespace hierarch::cli
