#pragma once
// Names of a scenario resolved against the simulation world: robot frames to
// Bullet links, scene objects to indices; a mistake is a ConfigError at the
// scenario node's line, with a suggestion.
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::sandbox {

class SceneLookup {
 public:
  explicit SceneLookup(const SimulationWorld& world);
  const SimulationWorld& world() const { return world_; }
  /// The Bullet link of a robot frame (-1 the base); fails at node's `frame`.
  int link(const ConfigNode& node, const std::string& frame) const;
  /// The link whose collider carries the frame's contacts (SimulationWorld::robotContactLink).
  int contactLink(const ConfigNode& node, const std::string& frame) const;
  /// The index of a scene object; fails at node's `object`.
  int object(const ConfigNode& node, const std::string& name) const;

 private:
  const SimulationWorld& world_;
  std::vector<std::string> object_names_;
};

}  // namespace hierarch::sandbox
