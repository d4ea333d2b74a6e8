#pragma once
// Runs a scenario's timeline and state machine against the controller: at
// each period, before Controller::update, it fires the events that are due
// (targets, trajectories, alpha transitions, hierarchy changes, insertions and
// deletions), feeds the active trajectories, and follows the state machine's
// transitions. It records every event and every phase (the hierarchy events).
// Event handling may allocate (events are rare); a period without an event
// does not.
#include <string>
#include <vector>

#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/lemniscate_trajectory.hpp"
#include "hierarch/sandbox/priority_mirror.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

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

class ScenarioDirector {
 public:
  /// Checks every name against the controller and the world; throws
  /// ConfigError (file:line) for unknown tasks, frames, objects, bad sizes.
  ScenarioDirector(const Scenario& scenario, Controller& controller, SimulationWorld& world);

  /// Everything due at time t, before Controller::update(state, t).
  void beforeUpdate(double t);
  /// Closes the last phase at the end time.
  void finish(double t_end);

  bool isGhc() const { return ghc_; }
  /// Index of the state machine's current state in Scenario::states (-1: no state machine).
  int currentState() const { return state_; }
  const PriorityMirror& alphas() const { return mirror_; }
  /// Increases whenever tasks are added or removed (task indices change).
  int structureVersion() const { return structure_version_; }
  const std::vector<PhaseRecord>& phases() const { return phases_; }
  const std::vector<EventRecord>& events() const { return events_; }
  int currentPhase() const { return static_cast<int>(phases_.size()) - 1; }
  /// The hierarchy string of the controller's (or GHC's target) order.
  std::string hierarchyString(const std::vector<std::vector<std::string>>& levels) const;

 private:
  struct Pending {
    double time;
    const ScenarioEvent* event;
    bool structural;  ///< The deferred end of an insert/delete (non-GHC solvers).
    std::string origin;
  };
  struct Trajectory {
    std::string task;
    MotionTask* motion = nullptr;
    LemniscateTrajectory path;
  };
  /// A task weight moved from `from` to `to` over [t0, t1] (cosine profile,
  /// as the GHC alphas), by a hierarchy event's `weights` with a duration.
  struct WeightRamp {
    std::string task;
    double from = 1.0, to = 1.0, t0 = 0.0, t1 = 0.0;
  };
  /// A task target moved from `from` to `to` over [t0, t1] (cosine profile),
  /// by a `set_target` with a duration.
  struct TargetRamp {
    std::string task;
    VectorX from, to, value;
    double t0 = 0.0, t1 = 0.0;
  };
  struct ResolvedTransition {
    int link = -2, object = -1;
  };

  void validateEvent(const ScenarioEvent& e);
  void schedule(double time, const ScenarioEvent* e, bool structural, const std::string& origin);
  void apply(const Pending& p, double t);
  void applyHierarchy(const ScenarioEvent& e, double t);
  void enterState(int state, double t);
  void resolveTrajectories();
  std::vector<std::vector<std::string>> controllerLevels() const;
  /// GHC: the level of every task of the mirror in `levels` (-1: in none).
  std::vector<int> levelOfTasks(const std::vector<std::vector<std::string>>& levels) const;
  /// GHC: the alpha_ij the hierarchy `level` gives, with the deleted tasks
  /// taken out: nobody is projected into a deleted task (alpha_kd = 0, so
  /// alpha_dk = 1); between two deleted or two present tasks, the strict alpha.
  double ghcTargetAlpha(const std::vector<int>& level, int i, int j) const;
  /// GHC: moves alpha_ij to `target` now (duration 0) or over [t, t + duration]
  /// (solver and mirror), unless it already settles there.
  void moveAlpha(int i, int j, double target, double t, double duration);
  void log(double t, const std::string& text);

  const Scenario& scenario_;
  Controller& controller_;
  SimulationWorld& world_;
  bool ghc_ = false;
  PriorityMirror mirror_;
  std::vector<std::string> ghc_task_names_;  ///< Task order of the mirror.
  std::vector<std::vector<std::string>> ghc_levels_;
  std::vector<char> ghc_deleted_;  ///< GHC: task deleted (alpha_ii -> 1) by a `delete` event.
  std::vector<Pending> pending_;
  std::vector<Trajectory> trajectories_;
  std::vector<WeightRamp> weight_ramps_;
  std::vector<TargetRamp> target_ramps_;
  Vector3 p_, v_, a_;
  std::vector<PhaseRecord> phases_;
  std::vector<EventRecord> events_;
  int hierarchy_events_ = 0;
  int structure_version_ = 0;
  int state_ = -1;
  double state_entered_ = 0.0;
  std::vector<std::vector<ResolvedTransition>> resolved_;
};

}  // namespace hierarch::sandbox
