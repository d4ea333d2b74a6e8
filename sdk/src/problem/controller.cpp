#include "hierarch/problem/controller.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <filesystem>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/model.hpp"
#include "hierarch/problem/robot_state_reader.hpp"

namespace hierarch {
namespace {

std::vector<std::string> taskNames(const std::vector<std::unique_ptr<Task>>& tasks) {
  std::vector<std::string> out;
  for (const auto& t : tasks) out.push_back(t->name());
  return out;
}

bool allFinite(const VectorX& x) { return x.allFinite(); }

UrdfModelOptions::Base parseBase(const ConfigNode& robot) {
  const std::string base = robot.get<std::string>("base", "auto");
  if (base == "auto") return UrdfModelOptions::Base::Auto;
  if (base == "fixed") return UrdfModelOptions::Base::Fixed;
  if (base == "floating") return UrdfModelOptions::Base::Floating;
  robot.failAt("base", "expected 'fixed', 'floating' or 'auto', got '" + base + "'");
}

}  // namespace

void computeControlQuantities(const Model& model, Data& data, const RobotState& state) {
  crba(model, data, state.q);
  nonLinearEffects(model, data, state.q, state.v);
  computeJointJacobians(model, data, state.q);
  forwardKinematicsZeroAcceleration(model, data, state.q, state.v);
}

Controller::Controller(Model model, double dt) : model_(std::move(model)), data_(model_), dt_(dt) {}

Controller::~Controller() = default;

std::unique_ptr<Controller> Controller::fromFile(const std::string& path, const ControllerOverrides& overrides,
                                                 PluginRegistry& registry) {
  return fromConfig(ConfigNode::loadFile(path), overrides, registry);
}

// A function-try-block: a yaml-cpp exception from code that reads the YAML
// tree directly (a plugin's own parsing, say) still names the file and line.
std::unique_ptr<Controller> Controller::fromConfig(const ConfigNode& config, const ControllerOverrides& overrides,
                                                   PluginRegistry& registry) try {
  if (!config.isMap()) config.fail("the configuration must be a map (robot, tasks, constraints, solver, qp)");
  // --- Robot -------------------------------------------------------------
  const ConfigNode robot = config.child("robot", "robot");
  if (!robot.valid()) config.fail("missing required key 'robot'");
  std::filesystem::path urdf = robot.get<std::string>("urdf");
  if (urdf.is_relative()) urdf = std::filesystem::path(config.directory()) / urdf;
  UrdfModelOptions model_options;
  model_options.base = parseBase(robot);
  Model model;
  try {
    model = buildModelFromUrdfFile(urdf.string(), model_options);
  } catch (const ModelError& e) {
    robot.failAt("urdf", e.what());
  }
  if (robot.has("gravity")) {
    const VectorX g = robot.vector("gravity", 3);
    if (!g.allFinite()) robot.failAt("gravity", "expected 3 finite numbers");
    model.gravity = g;
  }
  robot.checkNoUnknownKeys();
  const double dt = config.get<double>("control_period", 0.001);
  if (!(dt > 0.0)) config.failAt("control_period", "must be positive");

  std::unique_ptr<Controller> c(new Controller(std::move(model), dt));
  c->registry_ = &registry;
  {
    const ConfigNode initial = config.child("initial_state", "initial_state");
    c->initial_state_ = readRobotState(c->model_, initial);
    if (initial.valid()) initial.checkNoUnknownKeys();
  }
  c->fallback_damping_ = config.get<double>("fallback_damping", 0.0);

  // --- Constraints first: they declare the contact-wrench variables --------
  std::vector<ContactDeclaration> contacts;
  for (const ConfigNode& node : config.sequence("constraints", "constraint")) {
    const std::string name = node.get<std::string>("name");
    const ConfigNode named = node.withContext("constraint '" + name + "'");
    const std::string type = named.get<std::string>("type");
    for (const auto& existing : c->constraints_)
      if (existing->name() == name) named.failAt("name", "duplicate constraint name '" + name + "'");
    ConstraintSetup setup{c->model_, named, name, dt};
    try {
      c->constraints_.push_back(registry.createConstraint(type, setup));
    } catch (const RegistryError& e) {
      named.failAt("type", e.what());
    }
    named.checkNoUnknownKeys();
    for (const ContactDeclaration& d : c->constraints_.back()->declaredContacts()) {
      for (const ContactDeclaration& other : contacts)
        if (other.name == d.name) named.fail("contact '" + d.name + "' is declared twice");
      contacts.push_back(d);
    }
  }
  c->layout_ = VariableLayout(c->model_, contacts);
  for (auto& constraint : c->constraints_) constraint->setup(c->layout_);

  // --- Tasks ---------------------------------------------------------------
  for (const ConfigNode& node : config.sequence("tasks", "task")) c->addTask(node, -1);
  if (c->tasks_.empty()) config.fail("no task: add at least one under 'tasks'");

  // --- Priorities and solver -----------------------------------------------
  const ConfigNode solver = config.child("solver", "solver");
  if (!solver.valid()) config.fail("missing required key 'solver'");
  c->priorities_.levels.clear();
  if (solver.has("levels")) {
    const YAML::Node levels = solver.child("levels").yaml();
    if (!levels.IsSequence()) solver.failAt("levels", "expected a list of lists of task names");
    std::vector<bool> placed(c->tasks_.size(), false);
    for (const YAML::Node& level : levels) {
      std::vector<int> indices;
      const YAML::Node names = level.IsSequence() ? level : YAML::Node(std::vector<YAML::Node>{level});
      for (const YAML::Node& n : names) {
        const std::string name = n.as<std::string>();
        const int index = c->taskIndex(name);
        if (index < 0)
          solver.failAt("levels", "unknown task '" + name + "'" + closestNameSuffix(name, taskNames(c->tasks_)));
        if (placed[index]) solver.failAt("levels", "task '" + name + "' appears twice");
        placed[index] = true;
        indices.push_back(index);
      }
      c->priorities_.levels.push_back(indices);
    }
    for (std::size_t i = 0; i < placed.size(); ++i)
      if (!placed[i]) solver.failAt("levels", "task '" + c->tasks_[i]->name() + "' is in no level");
  } else {
    for (int i = 0; i < c->numTasks(); ++i) c->priorities_.levels.push_back({i});
  }

  const ConfigNode qp = config.child("qp", "qp");
  const std::string configured_qp = qp.get<std::string>("type", "active-set");
  const std::string qp_type = !overrides.qp.empty() ? overrides.qp : configured_qp;
  try {
    registry.createQpBackend(qp_type, qp);  // fail early on an unknown type or bad option
  } catch (const RegistryError& e) {
    qp.failAt("type", e.what());
  }
  qp.checkNoUnknownKeys();
  const std::string configured_solver = solver.get<std::string>("type");
  const std::string solver_type = !overrides.solver.empty() ? overrides.solver : configured_solver;
  PluginRegistry* reg = &registry;
  SolverSetup setup{c->model_, c->layout_, solver, dt, [reg, qp_type, qp]() { return reg->createQpBackend(qp_type, qp); }};
  try {
    c->solver_ = registry.createSolver(solver_type, setup);
  } catch (const RegistryError& e) {
    solver.failAt("type", e.what());
  }
  solver.checkNoUnknownKeys();
  config.checkNoUnknownKeys();
  c->configureSolver();
  return c;
} catch (const YAML::Exception& e) {
  throw ConfigNode::yamlError(config.file(), e);
}

void Controller::addTask(const ConfigNode& node, int level) {
  const std::string name = node.get<std::string>("name");
  const ConfigNode named = node.withContext("task '" + name + "'");
  const std::string type = named.get<std::string>("type");
  if (taskIndex(name) >= 0) named.failAt("name", "duplicate task name '" + name + "'");
  TaskSetup setup{model_, layout_, named, name, dt_};
  try {
    tasks_.push_back(registry_->createTask(type, setup));
  } catch (const RegistryError& e) {
    named.failAt("type", e.what());
  } catch (const ModelError& e) {
    named.fail(e.what());
  }
  named.checkNoUnknownKeys();
  if (level >= 0) {
    if (level >= priorities_.numLevels()) priorities_.levels.resize(level + 1);
    priorities_.levels[level].push_back(numTasks() - 1);
    configureSolver();
  }
}

void Controller::removeTask(const std::string& name) {
  const int index = taskIndex(name);
  if (index < 0) throw ConfigError("no task '" + name + "'" + closestNameSuffix(name, taskNames(tasks_)));
  tasks_.erase(tasks_.begin() + index);
  for (auto& level : priorities_.levels) {
    level.erase(std::remove(level.begin(), level.end(), index), level.end());
    for (int& t : level)
      if (t > index) --t;
  }
  priorities_.levels.erase(std::remove_if(priorities_.levels.begin(), priorities_.levels.end(),
                                          [](const std::vector<int>& l) { return l.empty(); }),
                           priorities_.levels.end());
  configureSolver();
}

void Controller::setTaskLevel(const std::string& name, int level) {
  const int index = taskIndex(name);
  if (index < 0) throw ConfigError("no task '" + name + "'" + closestNameSuffix(name, taskNames(tasks_)));
  for (auto& l : priorities_.levels) l.erase(std::remove(l.begin(), l.end(), index), l.end());
  if (level >= priorities_.numLevels()) priorities_.levels.resize(level + 1);
  priorities_.levels[std::max(level, 0)].push_back(index);
  priorities_.levels.erase(std::remove_if(priorities_.levels.begin(), priorities_.levels.end(),
                                          [](const std::vector<int>& l) { return l.empty(); }),
                           priorities_.levels.end());
  configureSolver();
}

Task& Controller::task(const std::string& name) {
  const int index = taskIndex(name);
  if (index < 0) throw ConfigError("no task '" + name + "'" + closestNameSuffix(name, taskNames(tasks_)));
  return *tasks_[index];
}

int Controller::taskIndex(const std::string& name) const {
  for (int i = 0; i < numTasks(); ++i)
    if (tasks_[i]->name() == name) return i;
  return -1;
}

Constraint& Controller::constraint(const std::string& name) {
  std::vector<std::string> names;
  for (auto& c : constraints_) {
    if (c->name() == name) return *c;
    names.push_back(c->name());
  }
  throw ConfigError("no constraint '" + name + "'" + closestNameSuffix(name, names));
}

void Controller::setConstraintEnabled(const std::string& name, bool enabled) {
  Constraint& c = constraint(name);
  if (!c.setEnabled(enabled))
    throw ConfigError("constraint '" + name + "' (type '" + c.type() +
                      "') cannot be enabled or disabled at run time; only 'contact' constraints can");
}

void Controller::configureSolver() {
  task_views_.clear();
  for (auto& t : tasks_) task_views_.push_back(t.get());
  constraint_views_.clear();
  for (auto& c : constraints_) constraint_views_.push_back(c.get());
  if (solver_) solver_->configure(task_views_, priorities_, constraint_views_);
  output_.x = VectorX::Zero(layout_.size());
  output_.task_objectives = VectorX::Constant(static_cast<int>(tasks_.size()), std::numeric_limits<double>::quiet_NaN());
  command_.tau = VectorX::Zero(layout_.numActuated());
  command_.qdd = VectorX::Zero(layout_.nv());
  command_.wrenches = VectorX::Zero(layout_.numWrenches());
  command_.tasks.resize(tasks_.size());
  int max_rows = 0;
  for (int i = 0; i < numTasks(); ++i) {
    command_.tasks[i].name = tasks_[i]->name();
    command_.tasks[i].level = priorities_.levelOf(i);
    max_rows = std::max(max_rows, tasks_[i]->dimension());
  }
  residual_buffer_ = VectorX::Zero(max_rows);
  command_.message.reserve(256);
}

void Controller::writeFallback(const RobotState& state, bool state_valid) {
  command_.qdd.setZero();
  command_.wrenches.setZero();
  command_.tau.setZero();
  if (!state_valid) return;
  const VectorX& g = generalizedGravity(model_, data_, state.q);
  const int off = layout_.actuatedOffset();
  command_.tau = g.segment(off, layout_.numActuated()) - fallback_damping_ * state.v.segment(off, layout_.numActuated());
  if (!command_.tau.allFinite()) command_.tau.setZero();
}

const Command& Controller::update(const RobotState& state, double time) {
  const auto start = std::chrono::steady_clock::now();
  command_.iterations = 0;
  command_.message.clear();
  const bool valid = state.q.size() == model_.nq && state.v.size() == model_.nv && allFinite(state.q) &&
                     allFinite(state.v) &&
                     (state.measured_wrenches.size() == 0 || state.measured_wrenches.size() == layout_.numWrenches());
  if (!valid) {
    command_.status = SolveStatus::InvalidState;
    command_.message = "state has the wrong size or a non-finite entry";
    writeFallback(state, false);
  } else {
    computeControlQuantities(model_, data_, state);
    const ControlContext ctx{model_, data_, state, layout_, time, dt_};
    for (Task* t : task_views_) t->update(ctx);
    for (Constraint* c : constraint_views_) c->update(ctx);
    output_.status = SolveStatus::NotConfigured;
    output_.iterations = 0;
    output_.message = "";
    output_.task_objectives.setConstant(std::numeric_limits<double>::quiet_NaN());
    solver_->solve(ctx, task_views_, constraint_views_, output_);
    command_.iterations = output_.iterations;
    command_.status = output_.status;
    if (output_.status == SolveStatus::Optimal && !output_.x.allFinite()) {
      command_.status = SolveStatus::NumericalError;
      output_.message = "the solver returned a non-finite solution";
    }
    if (command_.status == SolveStatus::Optimal) {
      command_.qdd = output_.x.segment(layout_.qddOffset(), layout_.nv());
      command_.tau = output_.x.segment(layout_.tauOffset(), layout_.numActuated());
      command_.wrenches = output_.x.segment(layout_.wrenchOffset(), layout_.numWrenches());
    } else {
      command_.message = output_.message;
      writeFallback(state, true);
    }
    for (int i = 0; i < numTasks(); ++i) {
      const Task& t = *task_views_[i];
      auto r = residual_buffer_.head(t.dimension());
      r.noalias() = t.matrix() * output_.x;
      r -= t.vector();
      const bool ok = command_.status == SolveStatus::Optimal;
      command_.tasks[i].residual = ok ? r.norm() : 0.0;
      const double own = i < output_.task_objectives.size() ? output_.task_objectives[i] : command_.tasks[i].residual;
      command_.tasks[i].objective_residual = !ok ? 0.0 : std::isfinite(own) ? own : command_.tasks[i].residual;
      command_.tasks[i].error = t.error().norm();
    }
  }
  command_.solve_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  return command_;
}

}  // namespace hierarch
