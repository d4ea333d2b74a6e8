#pragma once
// DIR/scene.json of a run (docs/replay.md): what the replay page needs beside
// the log to draw the run — the robot (its URDF's path and text, fixed or
// floating base, the log columns of its configuration), the scene objects
// with their poses and sizes, the scenario's `robot_colliders:`, the phases
// and states, and the probes' replay columns (ReplayChannels).
#include <string>
#include <vector>

#include "hierarch/model/model.hpp"
#include "hierarch/sandbox/replay_channels.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/scenario_director.hpp"

namespace hierarch::sandbox {

struct SceneDescription {
  const Scenario* scenario = nullptr;
  const Model* model = nullptr;
  std::string solver;
  double control_period = 0.0, sim_time = 0.0;
  std::vector<PhaseRecord> phases;
  ReplayChannels channels;
};

/// The JSON text of scene.json. The URDF is read from model->source ("urdf":
/// null when it cannot be read).
std::string sceneDescriptionJson(const SceneDescription& scene);

}  // namespace hierarch::sandbox
