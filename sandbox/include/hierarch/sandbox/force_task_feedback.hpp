#pragma once
// Force tasks in closed loop (docs/sandbox.md, `force_tasks:`). Every period
// the normal contact force Bullet produced between a robot frame's link and a
// scene object during the last step, low-passed (`filter`, the time constant
// of a first-order filter, like an F/T sensor's), is fed to a force task
// (Task::setMeasurement), logged (`force_<task>`, `force_ref_<task>`,
// `force_state_<task>`) and scored. A task's periods are
//   * engaged: GHC — inserted or being inserted (its alpha_ii heads to 0);
//     other solvers — present in the controller;
//   * settling (state 1): engaged, fully inserted, and less than `settle` s
//     after the end of the task's last alpha change (any alpha_ik, alpha_ki:
//     insertion, priority rearrangement); other solvers: less than `settle` s
//     after the task was added;
//   * steady (state 2): engaged and past settling; 0 otherwise, and 0 outside
//     the entry's `states` (e.g. only in the contact state, not while the
//     force task is being lowered and deleted on release).
// A `wrench` task (a contact's force set-point, e.g. a hand's point contact
// switched on by the state machine) is scored the same way but fed nothing:
// F_ref is the norm of the force rows of its reference (its b), and its
// settling periods are the first `settle` s of each stay in the entry's
// `states` (a wrench task has no alpha of its own).
// Metrics: force_rms_error = rms of F - F_ref over the steady periods of every
// task, force_peak_error_after_transition = max |F - F_ref| over the settling
// periods (the transient a rearrangement leaves). A sandbox probe (probe.hpp).
#include <string>
#include <vector>

#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/scenario_director.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::sandbox {

class ForceTaskFeedback : public Probe {
 public:
  /// Resolves tasks, frames and objects (ConfigError file:line on a mistake)
  /// and adds the log columns. The forces are read from `forces` (the world
  /// itself, or a recorded run's tape).
  ForceTaskFeedback(const Scenario& scenario, Controller& controller, const SimulationWorld& world,
                    const NormalForceSource& forces, const ScenarioDirector& director, SimulationLog& log);

  bool empty() const { return channels_.empty(); }
  /// Log columns of the measured forces and of the references, one per task.
  std::vector<int> forceColumns() const;
  std::vector<int> referenceColumns() const;
  /// Whether `task` is one of the force tasks fed here.
  bool feeds(const std::string& task) const;
  /// Before Controller::update: the last measurement to every task present.
  void beforeUpdate(double t) override;
  /// After the simulation step of the period starting at t: measure, log, score.
  void recordStep(const ProbeInstant& now, double* row) override;
  /// Writes the force metrics (has_force_tasks and its keys).
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;

 private:
  struct Channel {
    std::string task;
    int link = -2, object = -1;
    double settle = 0.3;
    double smoothing = 1.0;   ///< low-pass coefficient per period
    std::vector<int> states;  ///< state-machine states in which the error counts (empty: all)
    int col_force = -1, col_ref = -1, col_state = -1;
    VectorX measured = VectorX::Zero(1);
    double fed = 0.0;  ///< the measurement given to the task before the last update
    double added_at = 0.0;
    bool present = false;
    bool wrench = false;         ///< a wrench task: scored, not fed
    bool in_states = false;      ///< in one of `states` at the last record
    double entered_states = 0.0; ///< when the current stay in `states` began
  };
  Controller& controller_;
  const NormalForceSource& forces_;
  const ScenarioDirector& director_;
  std::vector<Channel> channels_;
  double steady_sq_ = 0.0, peak_ = 0.0, dt_ = 0.001;
  int steady_n_ = 0, settling_n_ = 0;
};

}  // namespace hierarch::sandbox
