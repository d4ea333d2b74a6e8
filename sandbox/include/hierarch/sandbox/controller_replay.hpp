#pragma once
// Replays a recorded closed-loop run through Controller::update alone,
// without stepping Bullet (docs/performance.md, "Controller replay"): a fresh
// controller of the scenario gets, period by period, the recorded state, the
// scenario's timeline, state machine and trajectories run again, and the
// recorded contact forces for the `on_contact` conditions and the force
// tasks; so its solver sees the problems of the run, in the run's order, with
// the run's warm starts. Each update is timed in CPU time of the calling
// thread. The replay checks itself: its torques against the run's, its reads
// of contact forces against the run's.
#include <string>
#include <vector>

#include "hierarch/sandbox/controller_input_tape.hpp"
#include "hierarch/sandbox/yaml_overrides.hpp"

namespace hierarch::sandbox {

struct ReplayOptions {
  std::string solver;  ///< Override the controller's solver.type, as RunOptions::solver ("" = keep).
  ScenarioOverrides overrides;  ///< The run's RunOptions::overrides (a replay must pose the run's problems).
};

struct ReplayResult {
  std::vector<double> step_cpu_us;  ///< CPU time of each Controller::update (µs)
  std::vector<int> iterations;      ///< QP iterations of each update
  /// max over the periods of |tau_replay - tau_run|_inf (N·m): 0 when the
  /// replay reproduced its run bit for bit.
  double max_torque_difference = 0.0;
  int mismatched_steps = 0;  ///< periods that read other contact forces than the run (0 for a faithful replay)
  int failed_steps = 0;      ///< updates not solved as posed

  /// The p-quantile (0..1, nearest rank) of step_cpu_us.
  double stepTimeQuantile(double p) const;
  double maxStepTime() const;
  int maxIterations() const;
};

/// Throws ConfigError, ModelError or std::runtime_error as runScenario does,
/// and std::invalid_argument when the tape's sizes are not the scenario's robot's.
ReplayResult replayController(const std::string& scenario_path, const ControllerInputTape& tape,
                              const ReplayOptions& options = {});

}  // namespace hierarch::sandbox
