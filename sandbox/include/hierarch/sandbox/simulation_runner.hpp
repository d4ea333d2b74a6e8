#pragma once
// Runs a scenario in closed loop: builds the controller and the simulation
// world, steps them together for the scenario's duration (the director firing
// events), and writes DIR/log.csv, DIR/events.csv, DIR/metrics.json and the
// plots, DIR/scene.json and, when the replay assets were built, DIR/replay.html
// (docs/replay.md). The loop itself does not allocate: the log rows are preallocated.
#include <functional>
#include <string>
#include <vector>

#include "hierarch/model/model.hpp"
#include "hierarch/sandbox/controller_input_tape.hpp"
#include "hierarch/sandbox/run_metrics.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/simulation_world.hpp"
#include "hierarch/sandbox/yaml_overrides.hpp"

namespace hierarch::sandbox {

struct RunOptions {
  std::string solver;       ///< Override the controller's solver.type ("" = keep).
  std::string out_dir;      ///< "" = sandbox-out/<scenario name>
  double duration = -1.0;   ///< > 0: replaces the scenario's duration.
  bool plots = true;
  bool replay = true;       ///< write DIR/replay.html (when the build has the replay assets)
  /// `scenario.*` / `controller.*` overrides applied before the run (yaml_overrides.hpp).
  ScenarioOverrides overrides;
  /// Called about every 1% of the run with (sim time, duration).
  std::function<void(double, double)> progress;
  /// When set, receives what the run fed its controller, for replayController
  /// (the tape is reserved for the run: recording does not allocate).
  ControllerInputTape* record_inputs = nullptr;
};

struct RunResult {
  RunMetrics metrics;
  std::string out_dir, log_csv, events_csv, metrics_json, scene_json;
  std::string replay_html;     ///< "" when no page was written (see replay_warning)
  std::string replay_warning;
  std::vector<std::string> plots;
  std::string plot_warning;
  std::vector<EventRecord> events;
  int failed_steps = 0;  ///< Controller updates not solved as posed (status neither optimal nor limit-violated).
  std::string first_failure;  ///< "t = ...: status: message" of the first one.
};

/// Throws ConfigError (file:line), ModelError or std::runtime_error.
RunResult runScenario(const std::string& scenario_path, const RunOptions& options);

/// The scenario's Bullet world for a controller's model: the robot, the scene
/// objects and the `robot_colliders:` (ConfigError file:line on a mistake).
std::unique_ptr<SimulationWorld> buildScenarioWorld(const Scenario& scenario, const Model& model, double dt);

}  // namespace hierarch::sandbox
