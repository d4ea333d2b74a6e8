#pragma once
// Runs a scenario's timeline and state machine against the controller, as an
// application would: the timeline is an SDK EventTimeline, the state machine
// an SDK TaskSequencer (docs/sequencing.md), both applying their events
// through the Controller's run-time hierarchy API. The director adds only what
// is the sandbox's: the `on_contact` conditions (Bullet's contact forces fed
// to the sequencer), the `trajectory` events (lemniscates and sinusoids fed to
// position tasks), and the record of events and phases for the log. A period
// without an event does not allocate.
#include <string>
#include <vector>

#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/lemniscate_trajectory.hpp"
#include "hierarch/sandbox/normal_force_source.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/simulation_world.hpp"
#include "hierarch/sequencing/event_timeline.hpp"
#include "hierarch/sequencing/task_sequencer.hpp"

namespace hierarch::sandbox {

struct PhaseRecord {
  std::string name;
  std::string hierarchy;  ///< e.g. "elbow▷end_effector▷posture"
  double t_start = 0.0, t_end = 0.0;
};

struct EventRecord {
  double time = 0.0;
  std::string text;
};

/// The controller's alphas as the log reads them (the value in force at the
/// last update, and the end of a task's last change).
class AlphaView {
 public:
  explicit AlphaView(const Controller& c) : c_(&c) {}
  double value(int i, int j, double /*t: the last update's*/) const { return c_->priority(i, j); }
  double target(int i, int j) const { return c_->priorityTarget(i, j); }
  double lastChange(int i) const { return c_->lastPriorityChange(i); }

 private:
  const Controller* c_;
};

class ScenarioDirector {
 public:
  /// Checks every name against the controller and the world; throws
  /// ConfigError (file:line) for unknown tasks, frames, objects, bad sizes.
  /// The `on_contact` conditions read their forces from `forces` (the world
  /// itself, or a recorded run's tape).
  ScenarioDirector(const Scenario& scenario, Controller& controller, const SimulationWorld& world,
                   const NormalForceSource& forces);

  /// Everything due at time t, before Controller::update(state, t).
  void beforeUpdate(double t);
  /// Closes the last phase at the end time.
  void finish(double t_end);

  /// Whether the solver has GHC's priority matrix (alphas to log).
  bool isGhc() const { return controller_.hasPriorityMatrix(); }
  /// Index of the state machine's current state in Scenario::states (-1: no state machine).
  int currentState() const { return has_states_ ? sequencer_.currentState() : -1; }
  AlphaView alphas() const { return AlphaView(controller_); }
  /// Increases whenever the hierarchy or the task list changes.
  int structureVersion() const { return structure_version_; }
  const std::vector<PhaseRecord>& phases() const { return phases_; }
  const std::vector<EventRecord>& events() const { return events_; }
  int currentPhase() const { return static_cast<int>(phases_.size()) - 1; }
  /// "a▷b,c▷d" for levels of task names.
  static std::string hierarchyString(const Levels& levels);

 private:
  struct Trajectory {
    std::string task;
    MotionTask* motion = nullptr;
    LemniscateTrajectory path;
  };
  struct ContactTransition {
    int link = -2, object = -1;
    double force_above = 0.0;
  };

  void onEvent(double t, const ControllerEvent& e, const std::string& text, const std::string& origin);
  void startTrajectory(const ControllerEvent& e, double t);
  void resolveTrajectories();

  const Scenario& scenario_;
  Controller& controller_;
  const NormalForceSource& forces_;
  EventTimeline timeline_;
  TaskSequencer sequencer_;
  bool has_states_ = false;
  std::vector<ContactTransition> contacts_;  ///< per custom transition of the sequencer
  std::vector<Trajectory> trajectories_;
  Vector3 p_, v_, a_;
  std::vector<PhaseRecord> phases_;
  std::vector<EventRecord> events_;
  int hierarchy_events_ = 0;
  int structure_version_ = 0;
  int num_tasks_ = 0;
};

}  // namespace hierarch::sandbox
