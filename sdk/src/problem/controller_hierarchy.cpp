// The Controller's run-time hierarchy (docs/config.md, "Run-time hierarchy"):
// the calls an application makes between updates, and applySchedules(), which
// update() runs first and which does not allocate.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/problem/stack_config.hpp"

namespace hierarch {
namespace {

/// Whether the two hierarchies put the same tasks together in a level.
bool sameGrouping(const Priorities& a, const Priorities& b, int nt) {
  for (int i = 0; i < nt; ++i)
    for (int j = i + 1; j < nt; ++j) {
      const int ai = a.levelOf(i), bi = b.levelOf(i);
      if ((ai == a.levelOf(j)) != (bi == b.levelOf(j))) return false;
    }
  return true;
}

void checkTimes(double t, double duration, const std::string& what) {
  if (!std::isfinite(t)) throw ConfigError(what + ": the time must be finite");
  if (!(duration >= 0.0) || !std::isfinite(duration))
    throw ConfigError(what + ": the duration must be finite and >= 0, got " + std::to_string(duration));
}

}  // namespace

int Controller::requireTask(const std::string& name) const {
  const int index = taskIndex(name);
  if (index < 0) {
    const std::vector<std::string> names = taskNames();
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError("no task '" + name + "'" + closestNameSuffix(name, names) + "; known tasks: " + list);
  }
  return index;
}

void Controller::setTaskWeight(const std::string& name, double weight) {
  const int i = requireTask(name);
  if (!(weight >= 0.0) || !std::isfinite(weight))
    throw ConfigError("task '" + name + "': the weight must be finite and >= 0, got " + std::to_string(weight));
  tasks_[i]->setWeight(weight);
  weight_ramps_[i].active = false;
  if (!deleted_[i]) active_weight_[i] = weight;
}

Levels Controller::levels() const { return levelNames(priorities_, taskNames()); }

void Controller::setHierarchy(const Levels& levels, double t, double duration) {
  checkTimes(t, duration, "setHierarchy");
  const std::vector<std::string> names = taskNames();
  Priorities next;
  std::vector<char> placed(names.size(), 0);
  for (const auto& level : levels) {
    std::vector<int> indices;
    for (const std::string& name : level) {
      const int i = requireTask(name);
      if (placed[i]) throw ConfigError("setHierarchy: task '" + name + "' appears twice");
      placed[i] = 1;
      indices.push_back(i);
    }
    if (!indices.empty()) next.levels.push_back(indices);
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!placed[i]) throw ConfigError("setHierarchy: task '" + names[i] + "' is in no level");
  const bool regrouped = !sameGrouping(priorities_, next, numTasks());
  priorities_ = next;
  if (solver_->hasPriorityMatrix()) {
    // Which tasks share a level changes at t (ghc: one variable per level); the alphas move over the duration.
    if (regrouped) configureSolver();
    alphas_.moveTo(PrioritySchedule::strictAlphas(priorities_, deleted_, numTasks()), t, t + duration);
    alphas_pending_ = true;
    for (int k = 0; k < numTasks(); ++k) command_.tasks[k].level = priorities_.levelOf(k);
  } else if (!beginBlend(t, duration)) {
    configureSolver();  // hqp, tsid with instant switches: the levels switch now; weighted ignores them
  }
}

bool Controller::blendsLevelSwitches() const {
  return blend_level_switches_ && !solver_->hasPriorityMatrix() && std::string(solver_->type()) != "weighted";
}

Priorities Controller::solverPriorities() const {
  if (!solver_ || !blendsLevelSwitches()) return priorities_;
  Priorities p;
  for (const std::vector<int>& level : priorities_.levels) {
    std::vector<int> kept;
    for (const int t : level)
      if (!deleted_[t]) kept.push_back(t);
    if (!kept.empty()) p.levels.push_back(kept);
  }
  return p;
}

bool Controller::beginBlend(double t, double duration) {
  if (!blendsLevelSwitches() || !(duration > 0.0) || !make_solver_) return false;
  if (blend_.startsAt(t)) {  // changes of the same instant blend from the hierarchy before all of them
    blend_.extendTo(t + duration);
    configureSolver();
    return true;
  }
  std::unique_ptr<HierarchySolver> next = blend_.takeSpare();
  if (!next) next = make_solver_();
  blend_.start(std::move(solver_), t, t + duration, layout_.size(), task_views_);
  solver_ = std::move(next);
  configureSolver();
  return true;
}

void Controller::insertTask(const ConfigNode& task_config, int level, double t, double duration) {
  checkTimes(t, duration, "insertTask");
  const std::string name = task_config.get<std::string>("name");
  if (taskIndex(name) >= 0) task_config.failAt("name", "a task '" + name + "' exists already (insertTask(name) brings a deleted one back)");
  // Created deleted (weight 0 / alpha_ii = 1), then brought in like a re-insertion.
  const int n = numTasks();
  addTask(task_config, level < 0 ? priorities_.numLevels() : level);
  if (numTasks() != n + 1) return;
  deleted_[n] = 1;
  active_weight_[n] = tasks_[n]->weight();
  if (blendsLevelSwitches()) configureSolver();  // the solver in force leaves the new task out
  if (solver_->hasPriorityMatrix()) {
    std::vector<int> keep(static_cast<std::size_t>(numTasks()));
    for (int k = 0; k < numTasks(); ++k) keep[k] = k < n ? k : -1;
    alphas_.remap(keep, PrioritySchedule::strictAlphas(priorities_, deleted_, numTasks()));
    alphas_pending_ = true;
  } else {
    tasks_[n]->setWeight(0.0);
  }
  insertTask(name, t, duration);
}

void Controller::insertTask(const std::string& name, double t, double duration) {
  checkTimes(t, duration, "insertTask");
  const int i = requireTask(name);
  if (!deleted_[i]) return;
  deleted_[i] = 0;
  tasks_[i]->reset();
  if (solver_->hasPriorityMatrix()) {
    alphas_.moveTask(i, PrioritySchedule::strictAlphas(priorities_, deleted_, numTasks()), t, t + duration);
    alphas_pending_ = true;
    return;
  }
  if (blendsLevelSwitches()) {  // hqp, tsid: the new solver has the task in its level, at its weight
    weight_ramps_[i].active = false;
    tasks_[i]->setWeight(active_weight_[i]);
    if (!beginBlend(t, duration)) configureSolver();
    return;
  }
  // weighted: a cosine ramp of the weight; hqp, tsid with instant switches: the weight at t + duration.
  const bool ramps = std::string(solver_->type()) == "weighted";
  weight_ramps_[i] = ScalarRamp{tasks_[i]->weight(), active_weight_[i], ramps ? t : t + duration, t + duration, true};
}

void Controller::deleteTask(const std::string& name, double t, double duration) {
  checkTimes(t, duration, "deleteTask");
  const int i = requireTask(name);
  if (deleted_[i]) return;
  deleted_[i] = 1;
  if (solver_->hasPriorityMatrix()) {
    alphas_.moveTask(i, PrioritySchedule::strictAlphas(priorities_, deleted_, numTasks()), t, t + duration);
    alphas_pending_ = true;
    return;
  }
  const bool ramps = std::string(solver_->type()) == "weighted";
  active_weight_[i] = weight_ramps_[i].active ? weight_ramps_[i].to : tasks_[i]->weight();
  // hqp, tsid: the weight goes to 0 at t + duration, and with blended
  // switches the new solver leaves the task out of its levels from t on.
  weight_ramps_[i] = ScalarRamp{tasks_[i]->weight(), 0.0, ramps ? t : t + duration, t + duration, true};
  if (!beginBlend(t, duration) && blendsLevelSwitches()) configureSolver();
}

bool Controller::isDeleted(const std::string& name) const { return isDeleted(taskIndex(name)); }

void Controller::rampWeight(const std::string& name, double weight, double t, double duration) {
  checkTimes(t, duration, "rampWeight");
  const int i = requireTask(name);
  if (!(weight >= 0.0) || !std::isfinite(weight))
    throw ConfigError("task '" + name + "': the weight must be finite and >= 0, got " + std::to_string(weight));
  active_weight_[i] = weight;
  if (deleted_[i]) return;  // takes effect when the task is inserted again
  weight_ramps_[i] = ScalarRamp{tasks_[i]->weight(), weight, t, t + duration, true};
}

void Controller::rampTarget(const std::string& name, const VectorX& target, double t, double duration) {
  checkTimes(t, duration, "rampTarget");
  const int i = requireTask(name);
  Task& task = *tasks_[i];
  if (target.size() != task.targetSize())
    throw ConfigError("task '" + name + "' takes a target of " + std::to_string(task.targetSize()) + " numbers, got " +
                      std::to_string(target.size()));
  if (!target.allFinite()) throw ConfigError("task '" + name + "': the target has a non-finite entry");
  TargetRamp& r = target_ramps_[i];
  r.from = task.target();
  r.to = target;
  r.value = r.from;
  r.t1 = t;
  r.t2 = t + duration;
  r.active = true;
  if (duration == 0.0) {
    task.setTarget(target);
    r.active = false;
  }
}

bool Controller::setPriority(const std::string& task_i, const std::string& task_j, double alpha, double t,
                             double duration) {
  checkTimes(t, duration, "setPriority");
  const int i = requireTask(task_i), j = requireTask(task_j);
  if (!(alpha >= 0.0 && alpha <= 1.0)) throw ConfigError("setPriority: alpha must be in [0, 1], got " + std::to_string(alpha));
  if (!solver_->hasPriorityMatrix()) return false;
  alphas_.moveEntry(i, j, alpha, t, t + duration);
  if (i != j) alphas_.moveEntry(j, i, 1.0 - alpha, t, t + duration);
  alphas_pending_ = true;
  return true;
}

double Controller::priority(int task_i, int task_j) const {
  if (!solver_->hasPriorityMatrix() || task_i < 0 || task_j < 0 || task_i >= alphas_.numTasks() ||
      task_j >= alphas_.numTasks())
    return std::numeric_limits<double>::quiet_NaN();
  return alphas_.value(task_i, task_j);
}

double Controller::priorityTarget(int task_i, int task_j) const {
  if (!solver_->hasPriorityMatrix() || task_i < 0 || task_j < 0 || task_i >= alphas_.numTasks() ||
      task_j >= alphas_.numTasks())
    return std::numeric_limits<double>::quiet_NaN();
  return alphas_.target(task_i, task_j);
}

bool Controller::isDeleted(int task) const {
  if (task < 0 || task >= numTasks() || !deleted_[task]) return false;
  if (solver_->hasPriorityMatrix()) return alphas_.value(task, task) >= 1.0;
  return !weight_ramps_[task].active;
}

double Controller::lastPriorityChange(int task) const {
  if (task < 0 || task >= alphas_.numTasks()) return -std::numeric_limits<double>::infinity();
  return alphas_.lastChange(task);
}

bool Controller::hierarchyChanging(int i, double time) const {
  if (deleted_[i]) return true;
  if (solver_->hasPriorityMatrix()) return time < alphas_.lastChange(i);
  return weight_ramps_[i].active || blend_.active(time);
}

void Controller::applySchedules(double time) {
  for (int i = 0; i < numTasks(); ++i) {
    ScalarRamp& w = weight_ramps_[i];
    if (w.active) {
      if (time >= w.t1) tasks_[i]->setWeight(w.at(time));
      if (w.done(time)) w.active = false;
    }
    TargetRamp& r = target_ramps_[i];
    if (r.active && time >= r.t1) {
      const double s = cosineProgress(time, r.t1, r.t2);
      r.value = r.from + s * (r.to - r.from);
      tasks_[i]->setTarget(r.value);
      if (time >= r.t2) r.active = false;
    }
  }
  if (solver_->hasPriorityMatrix()) {
    const bool changed = alphas_.advance(time);
    if (changed || alphas_pending_) solver_->setPriorities(alphas_.values());
    alphas_pending_ = false;
  }
}

}  // namespace hierarch
