#pragma once
// The controller: owns the model, data, tasks, constraints and the hierarchy
// solver, and turns a robot state into a Command once per control period.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hierarch/problem/command.hpp"
#include "hierarch/problem/cosine_ramp.hpp"
#include "hierarch/problem/elastic_relaxation.hpp"
#include "hierarch/problem/fallback_policy.hpp"
#include "hierarch/problem/hierarchy_solver.hpp"
#include "hierarch/problem/priority_schedule.hpp"
#include "hierarch/problem/solution_blend.hpp"
#include "hierarch/registry/plugin_registry.hpp"

namespace hierarch {

struct ControllerOverrides {
  std::string solver;  ///< Replace solver.type when not empty (its options: the `solver.<type>` block).
  std::string qp;      ///< Replace qp.type when not empty.
};

/// Task names, level by level, the highest first.
using Levels = std::vector<std::vector<std::string>>;

class Controller {
 public:
  /// Builds everything a YAML configuration describes (docs/config.md).
  /// Throws ConfigError (file:line: item: what), ModelError or RegistryError.
  static std::unique_ptr<Controller> fromFile(const std::string& path, const ControllerOverrides& overrides = {},
                                              PluginRegistry& registry = PluginRegistry::global());
  static std::unique_ptr<Controller> fromConfig(const ConfigNode& config, const ControllerOverrides& overrides = {},
                                                PluginRegistry& registry = PluginRegistry::global());
  ~Controller();

  /// One control step. Never throws, never returns non-finite numbers, does
  /// not allocate (after the first call).
  const Command& update(const RobotState& state, double time);
  /// The command of the last update (task errors, status).
  const Command& lastCommand() const { return command_; }

  const Model& model() const { return model_; }
  const VariableLayout& layout() const { return layout_; }
  double controlPeriod() const { return dt_; }
  /// The configuration's initial state (neutral and at rest by default).
  const RobotState& initialState() const { return initial_state_; }
  /// What the controller commands when a step fails (the `fallback:` node).
  const FallbackPolicy& fallbackPolicy() const { return fallback_; }

  /// What the solver does not honour of this configuration (stated once, at
  /// set-up and after every structural change; `hierarch solve` prints them).
  const std::vector<std::string>& warnings() const { return solver_->warnings(); }

  // --- Structure (may allocate; never call from inside the control step) ---
  int numTasks() const { return static_cast<int>(tasks_.size()); }
  Task& task(const std::string& name);
  Task& task(int index) { return *tasks_[index]; }
  int taskIndex(const std::string& name) const;  ///< -1 when absent
  std::vector<std::string> taskNames() const;    ///< in the controller's order
  const Priorities& priorities() const { return priorities_; }
  /// Task creation from a YAML node as in the config's `tasks` list, into
  /// level `level` (a new lowest level when level < 0 or past the last).
  void addTask(const ConfigNode& task_config, int level);
  void removeTask(const std::string& name);
  /// Moves a task to another level (creating levels as needed).
  void setTaskLevel(const std::string& name, int level);
  /// Validated (ConfigError on a negative or non-finite weight); allocation-free.
  void setTaskWeight(const std::string& name, double weight);
  HierarchySolver& solver() { return *solver_; }
  const HierarchySolver& solver() const { return *solver_; }
  Constraint& constraint(const std::string& name);
  Constraint& constraint(int index) { return *constraints_[index]; }
  /// Switches a constraint on or off at run time (Constraint::setEnabled;
  /// allocation-free, takes effect at the next update). Throws ConfigError
  /// for an unknown name (with a suggestion) and for a constraint whose type
  /// cannot be switched (only `contact` can).
  void setConstraintEnabled(const std::string& name, bool enabled);
  int numConstraints() const { return static_cast<int>(constraints_.size()); }
  /// The YAML a task or constraint was built from (its keys, e.g. `frame`, `limit`).
  const ConfigNode& taskConfig(int index) const { return task_configs_[static_cast<std::size_t>(index)]; }
  const ConfigNode& constraintConfig(int index) const { return constraint_configs_[static_cast<std::size_t>(index)]; }

  // --- Run-time hierarchy (docs/config.md, "Run-time hierarchy") -----------
  // Called between updates with the time t of the next update; each change
  // runs over [t, t + duration] inside update(), which stays allocation-free.
  // What each solver does: with a priority matrix (ghc, ghc-quasistatic) the
  // alphas follow cosine ramps (GHC eq. 20); weighted ramps the weights of
  // inserted and deleted tasks; hqp and tsid (`level_switches: blend`, the
  // default) solve the hierarchy before and after the change over the
  // duration and blend the two solutions by the same cosine (SolutionBlend);
  // with `level_switches: instant` they switch levels at t and insert or
  // delete a task at t + duration (its weight 0 until then / from then on).
  // Unknown names, bad levels and bad sizes throw ConfigError.

  /// The hierarchy in force (the target of a transition under way).
  Levels levels() const;
  /// Rearranges the tasks into `levels` (every task in exactly one level).
  void setHierarchy(const Levels& levels, double t, double duration);
  /// Creates a task from its YAML and brings it in over the duration, into
  /// `level` as addTask. Throws if a task of that name exists.
  void insertTask(const ConfigNode& task_config, int level, double t, double duration);
  /// Brings a deleted task back, into its level, over the duration.
  void insertTask(const std::string& name, double t, double duration);
  /// Takes a task out over the duration; it stays in the list (insertTask(name) brings it back).
  void deleteTask(const std::string& name, double t, double duration);
  /// Deleted and faded out (alpha_ii = 1, or its weight at 0): it acts no more.
  bool isDeleted(const std::string& name) const;
  bool isDeleted(int task) const;
  /// Moves a task's weight (>= 0) to `weight` over the duration.
  void rampWeight(const std::string& name, double weight, double t, double duration);
  /// Moves a task's target to `target` (Task::targetSize numbers) over the duration.
  void rampTarget(const std::string& name, const VectorX& target, double t, double duration);
  /// GHC's alpha_ij (and alpha_ji = 1 - alpha, i != j) to `alpha` over the
  /// duration. False, and nothing changes, for a solver without alphas.
  bool setPriority(const std::string& task_i, const std::string& task_j, double alpha, double t, double duration);
  bool hasPriorityMatrix() const { return solver_->hasPriorityMatrix(); }
  /// alpha_ij in force at the last update (NaN for solvers without alphas).
  double priority(int task_i, int task_j) const;
  /// The alpha_ij a transition under way settles at (NaN for solvers without alphas).
  double priorityTarget(int task_i, int task_j) const;
  /// The end of the last scheduled change of an alpha of task i (-inf: none).
  double lastPriorityChange(int task) const;

 private:
  struct TargetRamp {
    VectorX from, to, value;
    double t1 = 0.0, t2 = 0.0;
    bool active = false;
  };
  Controller(Model model, double dt);
  void readSolver(const ConfigNode& config, const ControllerOverrides& overrides);
  void configureSolver();
  /// hqp, tsid under `level_switches: blend`: the solver in force goes on
  /// solving the hierarchy before the change over [t, t + duration]; a new
  /// instance, configured now, solves the one after it. False (nothing
  /// done) when the solver or the configuration does not blend.
  bool beginBlend(double t, double duration);
  /// The solver's step, with a level switch under way blended as configured.
  void solveHierarchy(const ControlContext& ctx);
  bool blendsLevelSwitches() const;
  /// The levels the solver is configured with: priorities_, less the
  /// deleted tasks when level switches blend (they leave the levels instead
  /// of taking weight 0).
  Priorities solverPriorities() const;
  void resizeSchedules();
  void pushPriorities();
  void applySchedules(double time);
  /// Whether task i is deleted or a scheduled change of its priorities or
  /// weight has not ended at `time` (Task::setHierarchyChanging).
  bool hierarchyChanging(int i, double time) const;
  void checkUnenforcedRows();
  void solveStep(const RobotState& state, double time);
  void writeFallback(const RobotState& state, bool state_valid);
  void clampToTorqueBounds();
  void recoverInfeasibleStep(const ControlContext& ctx);
  void describeFailureCause(bool relaxed);
  int requireTask(const std::string& name) const;

  Model model_;
  Data data_;
  double dt_;
  VariableLayout layout_;
  RobotState initial_state_;
  PluginRegistry* registry_ = nullptr;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::vector<ConfigNode> task_configs_, constraint_configs_;
  std::vector<Task*> task_views_;
  std::vector<Constraint*> constraint_views_;
  Priorities priorities_;
  std::unique_ptr<HierarchySolver> solver_;
  std::function<std::unique_ptr<HierarchySolver>()> make_solver_;  ///< A new instance of the configured solver.
  bool blend_level_switches_ = true;  ///< `level_switches: blend` (default) or `references`; false: `instant`.
  bool steer_references_ = false;     ///< `level_switches: references` (SolutionBlend::steerReferences).
  SolutionBlend blend_;
  SolverOutput output_;
  Command command_;
  FallbackPolicy fallback_;
  ElasticRelaxation relaxation_;
  static constexpr std::size_t kMessageCapacity = 512;
  VectorX residual_buffer_, check_buffer_;
  // Run-time hierarchy: per task, in task order.
  std::vector<ScalarRamp> weight_ramps_;
  std::vector<TargetRamp> target_ramps_;
  std::vector<char> deleted_;
  std::vector<double> active_weight_;  ///< The weight a task gets back when (re-)inserted.
  PrioritySchedule alphas_;
  bool alphas_pending_ = false;
};

}  // namespace hierarch
