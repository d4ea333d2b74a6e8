#pragma once
// A probe: one measurement of a closed-loop run (docs/sandbox.md, "Probes").
// It owns the interpretation of its scenario section, adds its log columns
// when it is built, fills them every period, and writes its metrics and plot
// panels at the end; the runner only steps the world and the controller and
// calls the probes. A log row describes one control instant t:
//   recordInstant  before the Bullet step: the state at t (poses, the CoM),
//                  the command the controller computed at t;
//   recordStep     after the step: what that command produced during
//                  [t, t + dt] (contact forces, F/T readings, estimates).
// Recording does not allocate (the log rows are preallocated).
#include "hierarch/problem/command.hpp"
#include "hierarch/problem/robot_state.hpp"
#include "hierarch/sandbox/gnuplot_plots.hpp"
#include "hierarch/sandbox/replay_channels.hpp"
#include "hierarch/sandbox/run_metrics.hpp"
#include "hierarch/sandbox/scenario_director.hpp"
#include "hierarch/sandbox/simulation_log.hpp"

namespace hierarch::sandbox {

/// One control period as the probes see it.
struct ProbeInstant {
  int step = 0;               ///< k: t = k dt
  double t = 0.0;
  const RobotState* state = nullptr;   ///< measured at t, before the step
  const Command* command = nullptr;    ///< computed at t from *state
  double solve_time_us = 0.0;          ///< Controller::update's wall time
};

class Probe {
 public:
  virtual ~Probe() = default;
  /// Before Controller::update at t (e.g. feed the last measurement to a task).
  virtual void beforeUpdate(double /*t*/) {}
  /// Before the step: the columns of the instant t.
  virtual void recordInstant(const ProbeInstant& /*now*/, double* /*row*/) {}
  /// After the step: the columns of what happened during [t, t + dt].
  virtual void recordStep(const ProbeInstant& /*now*/, double* /*row*/) {}
  /// After the run (the director's phases closed): the metrics, from the log
  /// or from what the probe accumulated.
  virtual void finish(SimulationLog& /*log*/, RunMetrics& /*metrics*/) {}
  /// The probe's plot panels.
  virtual void addPlots(PlotRequest& /*plot*/) const {}
  /// Lines the probe adds to events.csv (read after finish()); nullptr: none.
  virtual const std::vector<EventRecord>* events() const { return nullptr; }
  /// The probe's columns that the replay page reads (scene.json).
  virtual void describeReplay(ReplayChannels& /*channels*/) const {}
};

}  // namespace hierarch::sandbox
