#include "hierarch/sandbox/probes/scene_lookup.hpp"

#include "hierarch/config/closest_name.hpp"

namespace hierarch::sandbox {

SceneLookup::SceneLookup(const SimulationWorld& world) : world_(world) {
  for (int i = 0; i < world.numObjects(); ++i) object_names_.push_back(world.object(i).name);
}

int SceneLookup::link(const ConfigNode& node, const std::string& frame) const {
  const int link = world_.robotLink(frame);
  if (link < -1) node.failAt("frame", "unknown robot frame '" + frame + "'");
  return link;
}

int SceneLookup::contactLink(const ConfigNode& node, const std::string& frame) const {
  const int link = world_.robotContactLink(frame);
  if (link < -1) node.failAt("frame", "unknown robot frame '" + frame + "'");
  return link;
}

int SceneLookup::object(const ConfigNode& node, const std::string& name) const {
  const int o = world_.objectIndex(name);
  if (o < 0) node.failAt("object", "unknown scene object '" + name + "'" + closestNameSuffix(name, object_names_));
  return o;
}

}  // namespace hierarch::sandbox
