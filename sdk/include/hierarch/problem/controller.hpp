#pragma once
// The controller: owns the model, data, tasks, constraints and the hierarchy
// solver, and turns a robot state into a Command once per control period.
#include <memory>
#include <string>
#include <vector>

#include "hierarch/problem/command.hpp"
#include "hierarch/problem/hierarchy_solver.hpp"
#include "hierarch/registry/plugin_registry.hpp"

namespace hierarch {

struct ControllerOverrides {
  std::string solver;  ///< Replace solver.type when not empty.
  std::string qp;      ///< Replace qp.type when not empty.
};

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

  const Model& model() const { return model_; }
  const VariableLayout& layout() const { return layout_; }
  double controlPeriod() const { return dt_; }
  /// The configuration's initial state (neutral and at rest by default).
  const RobotState& initialState() const { return initial_state_; }

  // --- Run time: structure changes happen here, not in update() ----------
  int numTasks() const { return static_cast<int>(tasks_.size()); }
  Task& task(const std::string& name);
  Task& task(int index) { return *tasks_[index]; }
  int taskIndex(const std::string& name) const;  ///< -1 when absent
  const Priorities& priorities() const { return priorities_; }
  /// Task creation from a YAML node as in the config's `tasks` list.
  void addTask(const ConfigNode& task_config, int level);
  void removeTask(const std::string& name);
  /// Moves a task to another level (creating levels as needed).
  void setTaskLevel(const std::string& name, int level);
  void setTaskWeight(const std::string& name, double weight) { task(name).setWeight(weight); }
  HierarchySolver& solver() { return *solver_; }
  Constraint& constraint(const std::string& name);
  /// Switches a constraint on or off at run time (Constraint::setEnabled;
  /// allocation-free, takes effect at the next update). Throws ConfigError
  /// for an unknown name (with a suggestion) and for a constraint whose type
  /// cannot be switched (only `contact` can).
  void setConstraintEnabled(const std::string& name, bool enabled);
  int numConstraints() const { return static_cast<int>(constraints_.size()); }

 private:
  Controller(Model model, double dt);
  void configureSolver();
  void writeFallback(const RobotState& state, bool state_valid);

  Model model_;
  Data data_;
  double dt_;
  VariableLayout layout_;
  RobotState initial_state_;
  PluginRegistry* registry_ = nullptr;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::vector<Task*> task_views_;
  std::vector<Constraint*> constraint_views_;
  Priorities priorities_;
  std::unique_ptr<HierarchySolver> solver_;
  SolverOutput output_;
  Command command_;
  double fallback_damping_ = 0.0;
  VectorX residual_buffer_;
};

}  // namespace hierarch
