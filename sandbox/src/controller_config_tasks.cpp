#include "hierarch/sandbox/controller_config_tasks.hpp"

namespace hierarch::sandbox {
namespace {

/// Calls f(entry) for every map entry of the `tasks` sequence; stops when f returns true.
template <typename F>
void forEachTask(const ConfigNode& controller, F&& f) {
  const YAML::Node tasks = controller.yaml()["tasks"];
  if (!tasks.IsSequence()) return;
  for (const YAML::Node& t : tasks)
    if (t.IsMap() && f(t)) return;
}

}  // namespace

std::vector<std::string> configTaskNames(const ConfigNode& controller) {
  std::vector<std::string> names;
  forEachTask(controller, [&](const YAML::Node& t) {
    if (t["name"].IsScalar()) names.push_back(t["name"].as<std::string>());
    return false;
  });
  return names;
}

std::string configTaskKey(const ConfigNode& controller, const std::string& task, const std::string& key) {
  std::string value;
  forEachTask(controller, [&](const YAML::Node& t) {
    if (!t["name"].IsScalar() || t["name"].as<std::string>() != task) return false;
    if (t[key].IsScalar()) value = t[key].as<std::string>();
    return true;
  });
  return value;
}

std::string firstCartesianFrame(const ConfigNode& controller) {
  std::string frame;
  forEachTask(controller, [&](const YAML::Node& t) {
    if (!t["type"].IsScalar() || t["type"].as<std::string>() != "cartesian" || !t["frame"].IsScalar()) return false;
    frame = t["frame"].as<std::string>();
    return true;
  });
  return frame;
}

}  // namespace hierarch::sandbox
