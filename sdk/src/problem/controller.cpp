#include "hierarch/problem/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <filesystem>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/model.hpp"
#include "hierarch/problem/declared_frames.hpp"
#include "hierarch/problem/robot_state_reader.hpp"
#include "hierarch/problem/stack_config.hpp"

namespace hierarch {
namespace {


bool allFinite(const VectorX& x) { return x.allFinite(); }

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

UrdfModelOptions::Base parseBase(const ConfigNode& robot) {
  const std::string base = robot.get<std::string>("base", "auto");
  if (base == "auto") return UrdfModelOptions::Base::Auto;
  if (base == "fixed") return UrdfModelOptions::Base::Fixed;
  if (base == "floating") return UrdfModelOptions::Base::Floating;
  robot.failAt("base", "expected 'fixed', 'floating' or 'auto', got '" + base + "'");
}

UrdfModelOptions::MimicJoints parseMimicJoints(const ConfigNode& robot) {
  const std::string policy = robot.get<std::string>("mimic_joints", "reject");
  if (policy == "reject") return UrdfModelOptions::MimicJoints::Reject;
  if (policy == "independent") return UrdfModelOptions::MimicJoints::Independent;
  robot.failAt("mimic_joints", "expected 'reject' or 'independent', got '" + policy + "'");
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
  model_options.mimic_joints = parseMimicJoints(robot);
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
  addDeclaredFrames(model, config);  // before the tasks and constraints look frames up
  const double dt = config.get<double>("control_period", 0.001);
  if (!(dt > 0.0)) config.failAt("control_period", "must be positive");

  std::unique_ptr<Controller> c(new Controller(std::move(model), dt));
  c->registry_ = &registry;
  {
    const ConfigNode initial = config.child("initial_state", "initial_state");
    c->initial_state_ = readRobotState(c->model_, initial);
    if (initial.valid()) initial.checkNoUnknownKeys();
  }
  c->fallback_ = FallbackPolicy::read(config);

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
    c->constraint_configs_.push_back(named);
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

  c->readSolver(config, overrides);
  config.checkNoUnknownKeys();
  c->configureSolver();
  return c;
} catch (const YAML::Exception& e) {
  throw ConfigNode::yamlError(config.file(), e);
}

void Controller::readSolver(const ConfigNode& config, const ControllerOverrides& overrides) {
  bool levels_given = false;
  priorities_ = readLevels(config, taskNames(), levels_given);

  const ConfigNode qp = config.child("qp", "qp");
  const std::string configured_qp = qp.get<std::string>("type", "active-set");
  const std::string qp_type = !overrides.qp.empty() ? overrides.qp : configured_qp;
  PluginRegistry& registry = *registry_;
  auto unknown_override = [](const char* option, const char* kind, const std::string& type,
                             const std::vector<std::string>& known) {
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    return ConfigError(std::string(option) + ": unknown " + kind + " type '" + type + "'" + closestNameSuffix(type, known) +
                       "; known types: " + list);
  };
  if (!overrides.qp.empty() && !contains(registry.qpBackendTypes(), overrides.qp))
    throw unknown_override("--qp", "QP backend", overrides.qp, registry.qpBackendTypes());
  try {
    registry.createQpBackend(qp_type, qp);  // fail early on an unknown type or bad option
  } catch (const RegistryError& e) {
    qp.failAt("type", e.what());
  }
  qp.checkNoUnknownKeys();

  const ConfigNode solver = config.child("solver", "solver");
  if (!solver.valid()) config.fail("missing required key 'solver' (`solver: {type: hqp}`; docs/config.md)");
  const std::vector<std::string> solver_types = registry.solverTypes();
  const std::vector<std::string> blocks = checkSolverNode(solver, solver_types);
  const std::string configured_solver = solver.get<std::string>("type");
  if (!overrides.solver.empty() && !contains(solver_types, overrides.solver))
    throw unknown_override("--solver", "solver", overrides.solver, solver_types);
  const std::string solver_type = !overrides.solver.empty() ? overrides.solver : configured_solver;
  PluginRegistry* reg = &registry;
  auto make_qp = [reg, qp_type, qp]() { return reg->createQpBackend(qp_type, qp); };
  // Every block is checked by its own solver (options and unknown keys), so
  // a mistake in a block another run will use is reported now.
  for (const std::string& block : blocks) {
    if (block == solver_type) continue;
    const ConfigNode options = solverOptions(solver, block);
    SolverSetup check{model_, layout_, options, dt_, make_qp, levels_given};
    try {
      registry.createSolver(block, check);
    } catch (const RegistryError& e) {
      solver.failAt(block, e.what());
    }
    options.checkNoUnknownKeys();
  }
  const ConfigNode options = solverOptions(solver, solver_type);
  SolverSetup setup{model_, layout_, options, dt_, make_qp, levels_given};
  try {
    solver_ = registry.createSolver(solver_type, setup);
  } catch (const RegistryError& e) {
    solver.failAt("type", e.what());
  }
  options.checkNoUnknownKeys();
  solver.checkNoUnknownKeys();
  make_solver_ = [reg, solver_type, setup]() { return reg->createSolver(solver_type, setup); };
  const std::string switches = config.get<std::string>("level_switches", "blend");
  if (switches != "blend" && switches != "references" && switches != "instant")
    config.failAt("level_switches", "expected 'blend', 'references' or 'instant', got '" + switches + "'");
  blend_level_switches_ = switches != "instant";
  steer_references_ = switches == "references";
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
  task_configs_.push_back(named);
  weight_ramps_.push_back(ScalarRamp{});
  target_ramps_.push_back(TargetRamp{});
  deleted_.push_back(0);
  active_weight_.push_back(tasks_.back()->weight());
  if (solver_) {  // run time: a new task joins `level` (or a new lowest level)
    if (level < 0 || level >= priorities_.numLevels()) {
      priorities_.levels.push_back({numTasks() - 1});
    } else {
      priorities_.levels[level].push_back(numTasks() - 1);
    }
    std::vector<int> keep(static_cast<std::size_t>(numTasks() - 1));
    for (int k = 0; k < numTasks() - 1; ++k) keep[k] = k;
    alphas_.remap(keep, PrioritySchedule::strictAlphas(priorities_, deleted_, numTasks()));
    blend_.stop();
    configureSolver();
  }
}

void Controller::removeTask(const std::string& name) {
  const int index = requireTask(name);
  tasks_.erase(tasks_.begin() + index);
  task_configs_.erase(task_configs_.begin() + index);
  weight_ramps_.erase(weight_ramps_.begin() + index);
  target_ramps_.erase(target_ramps_.begin() + index);
  deleted_.erase(deleted_.begin() + index);
  active_weight_.erase(active_weight_.begin() + index);
  std::vector<int> keep(static_cast<std::size_t>(numTasks() + 1));
  for (int k = 0; k <= numTasks(); ++k) keep[k] = k < index ? k : k == index ? -1 : k - 1;
  for (auto& level : priorities_.levels) {
    level.erase(std::remove(level.begin(), level.end(), index), level.end());
    for (int& t : level)
      if (t > index) --t;
  }
  priorities_.levels.erase(std::remove_if(priorities_.levels.begin(), priorities_.levels.end(),
                                          [](const std::vector<int>& l) { return l.empty(); }),
                           priorities_.levels.end());
  alphas_.remap(keep, PrioritySchedule::strictAlphas(priorities_, deleted_, numTasks()));
  blend_.stop();
  configureSolver();
}

void Controller::setTaskLevel(const std::string& name, int level) {
  const int index = requireTask(name);
  for (auto& l : priorities_.levels) l.erase(std::remove(l.begin(), l.end(), index), l.end());
  if (level >= priorities_.numLevels()) priorities_.levels.resize(level + 1);
  priorities_.levels[std::max(level, 0)].push_back(index);
  priorities_.levels.erase(std::remove_if(priorities_.levels.begin(), priorities_.levels.end(),
                                          [](const std::vector<int>& l) { return l.empty(); }),
                           priorities_.levels.end());
  blend_.stop();
  configureSolver();
}

Task& Controller::task(const std::string& name) {
  const int index = requireTask(name);
  return *tasks_[index];
}

std::vector<std::string> Controller::taskNames() const {
  std::vector<std::string> out;
  for (const auto& t : tasks_) out.push_back(t->name());
  return out;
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
  if (solver_) {
    const bool first = alphas_.numTasks() == 0 && numTasks() > 0;
    // The constraints' rows at the initial state, so that configure() can
    // tell which rows act on what (ghc-quasistatic skips those on qdd).
    if (initial_state_.q.size() == model_.nq && initial_state_.v.size() == model_.nv) {
      computeControlQuantities(model_, data_, initial_state_);
      const ControlContext ctx{model_, data_, initial_state_, layout_, 0.0, dt_};
      for (Constraint* c : constraint_views_) c->update(ctx);
    }
    solver_->configure(task_views_, solverPriorities(), constraint_views_);
    if (solver_->hasPriorityMatrix() && first) {
      // The solver's initial alphas (strict levels, or a configured matrix).
      Eigen::MatrixXd alpha(numTasks(), numTasks());
      for (int i = 0; i < numTasks(); ++i)
        for (int j = 0; j < numTasks(); ++j) alpha(i, j) = solver_->priority(i, j);
      alphas_.reset(alpha);
    } else if (first) {
      alphas_.reset(PrioritySchedule::strictAlphas(priorities_, deleted_, numTasks()));
    }
    alphas_pending_ = solver_->hasPriorityMatrix() && !first;
  }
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
  int max_inequalities = 0;
  for (const auto& c : constraints_) max_inequalities = std::max(max_inequalities, c->numInequalities());
  check_buffer_ = VectorX::Zero(max_inequalities);
  for (int i = 0; i < numTasks(); ++i) {
    TargetRamp& r = target_ramps_[i];
    const int n = tasks_[i]->targetSize();
    if (r.value.size() != n) r.from = r.to = r.value = VectorX::Zero(n), r.active = false;
  }
  command_.message.reserve(kMessageCapacity);
  relaxation_.configure(constraint_views_, layout_.size());
}

const Command& Controller::update(const RobotState& state, double time) {
  const auto start = std::chrono::steady_clock::now();
  command_.iterations = 0;
  command_.message.clear();
  command_.cause = FailureCause{};
  try {
    solveStep(state, time);
  } catch (const std::exception& e) {
    // A plugin broke its contract (update and solve must not throw): report
    // it and keep the defined, safe output.
    command_.status = SolveStatus::NumericalError;
    command_.message = "exception in the control step: ";
    command_.message += e.what();
    writeFallback(state, false);
  } catch (...) {
    command_.status = SolveStatus::NumericalError;
    command_.message = "unknown exception in the control step";
    writeFallback(state, false);
  }
  command_.solve_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  return command_;
}

void Controller::solveStep(const RobotState& state, double time) {
  const bool valid = state.q.size() == model_.nq && state.v.size() == model_.nv && allFinite(state.q) &&
                     allFinite(state.v) && std::isfinite(time) &&
                     (state.measured_wrenches.size() == 0 || state.measured_wrenches.size() == layout_.numWrenches());
  if (!valid) {
    command_.status = SolveStatus::InvalidState;
    command_.message = "state has the wrong size or a non-finite entry";
    writeFallback(state, false);
    return;
  }
  applySchedules(time);
  computeControlQuantities(model_, data_, state);
  const ControlContext ctx{model_, data_, state, layout_, time, dt_};
  for (int i = 0; i < numTasks(); ++i) tasks_[i]->setHierarchyChanging(hierarchyChanging(i, time));
  for (Task* t : task_views_) t->update(ctx);
  for (Constraint* c : constraint_views_) c->update(ctx);
  output_.status = SolveStatus::NotConfigured;
  output_.iterations = 0;
  output_.message = "";
  output_.task_objectives.setConstant(std::numeric_limits<double>::quiet_NaN());
  output_.failed_level = -1;
  solveHierarchy(ctx);
  command_.iterations = output_.iterations;
  command_.status = output_.status;
  command_.cause = FailureCause{};
  if (output_.status == SolveStatus::Optimal && !output_.x.allFinite()) {
    command_.status = SolveStatus::NumericalError;
    output_.message = "the solver returned a non-finite solution";
  }
  if (command_.status == SolveStatus::Infeasible)
    recoverInfeasibleStep(ctx);
  else if (command_.status != SolveStatus::Optimal)
    command_.message = output_.message;
  if (isSolverOutput(command_.status)) {
    command_.qdd = output_.x.segment(layout_.qddOffset(), layout_.nv());
    command_.tau = output_.x.segment(layout_.tauOffset(), layout_.numActuated());
    command_.wrenches = output_.x.segment(layout_.wrenchOffset(), layout_.numWrenches());
    if (command_.status == SolveStatus::Optimal) checkUnenforcedRows();
  } else {
    writeFallback(state, true);
  }
  const bool ok = isSolverOutput(command_.status);
  for (int i = 0; i < numTasks(); ++i) {
    const Task& t = *task_views_[i];
    auto r = residual_buffer_.head(t.dimension());
    r.noalias() = t.matrix() * output_.x;
    r -= t.vector();
    command_.tasks[i].residual = ok ? r.norm() : 0.0;
    const double own = i < output_.task_objectives.size() ? output_.task_objectives[i] : command_.tasks[i].residual;
    command_.tasks[i].objective_residual = !ok ? 0.0 : std::isfinite(own) ? own : command_.tasks[i].residual;
    command_.tasks[i].error = t.error().norm();
  }
}

void Controller::solveHierarchy(const ControlContext& ctx) {
  if (steer_references_ && blend_.solveOutgoing(ctx, task_views_, constraint_views_)) {
    // The new hierarchy, strict, for references steered from what the old one gives.
    blend_.steerReferences(ctx.time, task_views_);
    solver_->solve(ctx, task_views_, constraint_views_, output_);
    blend_.restoreReferences(task_views_);
    output_.iterations += blend_.outgoingIterations();
    output_.task_objectives.setConstant(std::numeric_limits<double>::quiet_NaN());  // of the steered references
    return;
  }
  solver_->solve(ctx, task_views_, constraint_views_, output_);
  if (output_.status == SolveStatus::Optimal) blend_.mix(ctx, task_views_, constraint_views_, output_);
}

void Controller::checkUnenforcedRows() {
  // Rows the solver does not enforce (its warnings() say which): a violation
  // beyond 1e-6 (relative to the bound's size) is reported, the command kept.
  for (int c = 0; c < numConstraints(); ++c) {
    if (solver_->enforcesInequalities(c)) continue;
    const Constraint& k = *constraint_views_[c];
    const int m = k.numInequalities();
    if (m == 0 || !k.enabled()) continue;
    auto v = check_buffer_.head(m);
    v.noalias() = k.inequalityMatrix() * output_.x;
    for (int r = 0; r < m; ++r) {
      const double lo = k.lowerBound()[r], hi = k.upperBound()[r];
      const double tol = 1e-6 * (1.0 + std::max(std::abs(std::isfinite(lo) ? lo : 0.0), std::abs(std::isfinite(hi) ? hi : 0.0)));
      if (v[r] < lo - tol || v[r] > hi + tol) {
        command_.status = SolveStatus::LimitViolated;
        command_.message = "constraint '";
        command_.message += k.name();
        command_.message += "' (type '";
        command_.message += k.type();
        command_.message += "', not enforced by solver '";
        command_.message += solver_->type();
        command_.message += "') is violated at row ";
        command_.message += std::to_string(r);  // short: within the reserved capacity
        return;
      }
    }
  }
}

}  // namespace hierarch
