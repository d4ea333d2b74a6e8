#include "hierarch/sandbox/scenario_director.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/sandbox/controller_config_tasks.hpp"

namespace hierarch::sandbox {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

const char* kindName(ScenarioEvent::Kind k) {
  switch (k) {
    case ScenarioEvent::Kind::SetTarget: return "set_target";
    case ScenarioEvent::Kind::Trajectory: return "trajectory";
    case ScenarioEvent::Kind::Transition: return "transition";
    case ScenarioEvent::Kind::Hierarchy: return "hierarchy";
    case ScenarioEvent::Kind::Insert: return "insert";
    case ScenarioEvent::Kind::Delete: return "delete";
    case ScenarioEvent::Kind::Enable: return "enable";
    case ScenarioEvent::Kind::Disable: return "disable";
  }
  return "?";
}

}  // namespace

ScenarioDirector::ScenarioDirector(const Scenario& scenario, Controller& controller, SimulationWorld& world)
    : scenario_(scenario), controller_(controller), world_(world) {
  ghc_ = std::strncmp(controller.solver().type(), "ghc", 3) == 0;
  for (int i = 0; i < controller.numTasks(); ++i) ghc_task_names_.push_back(controller.task(i).name());
  mirror_.reset(controller.numTasks(), controller.priorities());
  ghc_deleted_.assign(static_cast<std::size_t>(controller.numTasks()), 0);
  ghc_levels_ = controllerLevels();
  for (const ScenarioEvent& e : scenario.timeline) validateEvent(e);
  for (const ScenarioState& s : scenario.states) {
    for (const ScenarioEvent& e : s.on_enter) validateEvent(e);
    std::vector<ResolvedTransition> r;
    for (const StateTransition& tr : s.transitions) {
      ResolvedTransition x;
      if (tr.on_contact) {
        const ConfigNode c = tr.node.child("on_contact", tr.node.context() + ": on_contact");
        x.link = world.robotContactLink(tr.contact.frame);
        if (x.link < -1) c.failAt("frame", "unknown robot frame '" + tr.contact.frame + "'");
        x.object = world.objectIndex(tr.contact.object);
        if (x.object < 0) c.failAt("object", "unknown scene object '" + tr.contact.object + "'");
      }
      r.push_back(x);
    }
    resolved_.push_back(r);
  }
  pending_.reserve(64);
  trajectories_.reserve(8);
  weight_ramps_.reserve(16);
  target_ramps_.reserve(16);
  for (const ScenarioEvent& e : scenario.timeline) schedule(e.at, &e, false, "timeline");
  const bool hierarchy_at_zero =
      std::any_of(scenario.timeline.begin(), scenario.timeline.end(),
                  [](const ScenarioEvent& e) { return e.kind == ScenarioEvent::Kind::Hierarchy && e.at <= 0.0; });
  if (!hierarchy_at_zero) phases_.push_back({"initial", hierarchyString(controllerLevels()), 0.0, scenario.duration});
  if (!scenario.states.empty()) enterState(0, 0.0);
}

std::vector<std::vector<std::string>> ScenarioDirector::controllerLevels() const {
  std::vector<std::vector<std::string>> out;
  for (const auto& level : controller_.priorities().levels) {
    std::vector<std::string> names;
    for (const int t : level) names.push_back(controller_.task(t).name());
    out.push_back(names);
  }
  return out;
}

std::string ScenarioDirector::hierarchyString(const std::vector<std::vector<std::string>>& levels) const {
  std::string out;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    if (l > 0) out += "\u25B7";
    for (std::size_t k = 0; k < levels[l].size(); ++k) out += (k > 0 ? "," : "") + levels[l][k];
  }
  return out;
}

void ScenarioDirector::validateEvent(const ScenarioEvent& e) {
  std::vector<std::string> names;
  for (int i = 0; i < controller_.numTasks(); ++i) names.push_back(controller_.task(i).name());
  const std::vector<std::string> config_names = configTaskNames(scenario_.controller);
  const ConfigNode body = e.node.child(kindName(e.kind), kindName(e.kind));
  auto check_task = [&](const std::string& key, const std::string& task) {
    if (controller_.taskIndex(task) < 0)
      body.failAt(key, "unknown task '" + task + "'" + closestNameSuffix(task, names) + "; known tasks: " +
                           [&] {
                             std::string s;
                             for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
                             return s;
                           }());
  };
  switch (e.kind) {
    case ScenarioEvent::Kind::SetTarget: {
      check_task("task", e.task);
      const int size = controller_.task(e.task).targetSize();
      if (size != e.value.size())
        body.failAt("value", "task '" + e.task + "' takes " + std::to_string(size) + " numbers, got " +
                                 std::to_string(e.value.size()));
      break;
    }
    case ScenarioEvent::Kind::Trajectory: {
      check_task("task", e.task);
      Task& task = controller_.task(e.task);
      if (dynamic_cast<MotionTask*>(&task) == nullptr || task.targetSize() != 3)
        body.failAt("task", "task '" + e.task + "' is not a position task (a trajectory needs a 3-number target)");
      break;
    }
    case ScenarioEvent::Kind::Transition:
      check_task("task_i", e.task);
      check_task("task_j", e.task_j);
      break;
    case ScenarioEvent::Kind::Hierarchy: {
      std::vector<std::string> seen;
      for (const auto& level : e.levels)
        for (const std::string& t : level) {
          check_task("levels", t);
          if (std::find(seen.begin(), seen.end(), t) != seen.end()) body.failAt("levels", "task '" + t + "' appears twice");
          seen.push_back(t);
        }
      for (const std::string& n : names)
        if (std::find(seen.begin(), seen.end(), n) == seen.end()) body.failAt("levels", "task '" + n + "' is in no level");
      for (const auto& w : e.weights) check_task("weights", w.first);
      break;
    }
    case ScenarioEvent::Kind::Insert:
    case ScenarioEvent::Kind::Delete:
      if (std::find(config_names.begin(), config_names.end(), e.task) == config_names.end()) check_task("task", e.task);
      break;
    case ScenarioEvent::Kind::Enable:
    case ScenarioEvent::Kind::Disable: {
      Constraint* c = nullptr;
      try {
        c = &controller_.constraint(e.constraint);
      } catch (const ConfigError& err) {
        body.failAt("constraint", err.what());
      }
      if (std::strcmp(c->type(), "contact") != 0)
        body.failAt("constraint", "constraint '" + e.constraint + "' (type '" + c->type() +
                                      "') cannot be enabled or disabled at run time; only 'contact' constraints can");
      break;
    }
  }
}

void ScenarioDirector::schedule(double time, const ScenarioEvent* e, bool structural, const std::string& origin) {
  Pending p{time, e, structural, origin};
  const auto at = std::upper_bound(pending_.begin(), pending_.end(), p,
                                   [](const Pending& a, const Pending& b) { return a.time < b.time; });
  pending_.insert(at, p);
}

void ScenarioDirector::log(double t, const std::string& text) { events_.push_back({t, text}); }

void ScenarioDirector::enterState(int state, double t) {
  state_ = state;
  state_entered_ = t;
  const ScenarioState& s = scenario_.states[state];
  log(t, "state '" + s.name + "'");
  for (const ScenarioEvent& e : s.on_enter) schedule(t + e.at, &e, false, "state '" + s.name + "'");
}

void ScenarioDirector::resolveTrajectories() {
  for (Trajectory& tr : trajectories_) {
    const int index = controller_.taskIndex(tr.task);
    tr.motion = index >= 0 ? dynamic_cast<MotionTask*>(&controller_.task(index)) : nullptr;
  }
}

void ScenarioDirector::beforeUpdate(double t) {
  const double eps = 1e-9;
  // State machine: the first transition whose condition holds fires.
  if (state_ >= 0) {
    const ScenarioState& s = scenario_.states[state_];
    for (std::size_t k = 0; k < s.transitions.size(); ++k) {
      const StateTransition& tr = s.transitions[k];
      bool fire = false;
      if (tr.on_contact) {
        const ResolvedTransition& r = resolved_[state_][k];
        fire = world_.normalContactForce(r.link, r.object) > tr.contact.force_above;
      } else {
        fire = t - state_entered_ >= tr.after - eps;
      }
      if (fire) {
        const int next = static_cast<int>(
            std::find_if(scenario_.states.begin(), scenario_.states.end(),
                         [&](const ScenarioState& x) { return x.name == tr.to; }) -
            scenario_.states.begin());
        enterState(next, t);
        break;
      }
    }
  }
  while (!pending_.empty() && pending_.front().time <= t + eps) {
    const Pending p = pending_.front();
    pending_.erase(pending_.begin());
    apply(p, t);
  }
  for (const WeightRamp& r : weight_ramps_) {
    if (t < r.t0 - eps || controller_.taskIndex(r.task) < 0) continue;
    const double s = r.t1 > r.t0 ? std::min(1.0, (t - r.t0) / (r.t1 - r.t0)) : 1.0;
    controller_.setTaskWeight(r.task, r.from + (r.to - r.from) * (0.5 - 0.5 * std::cos(s * kPi)));
  }
  for (TargetRamp& r : target_ramps_) {
    if (t < r.t0 - eps || controller_.taskIndex(r.task) < 0) continue;
    const double s = std::min(1.0, (t - r.t0) / (r.t1 - r.t0));
    r.value = r.from + (r.to - r.from) * (0.5 - 0.5 * std::cos(s * kPi));
    controller_.task(r.task).setTarget(r.value);
  }
  for (Trajectory& tr : trajectories_) {
    if (tr.motion == nullptr) continue;
    tr.path.evaluate(t, p_, v_, a_);
    tr.motion->setTarget(p_);
    tr.motion->setReferenceVelocity(v_);
    tr.motion->setReferenceAcceleration(a_);
  }
}

void ScenarioDirector::apply(const Pending& p, double t) {
  const ScenarioEvent& e = *p.event;
  const std::string where = " (" + p.origin + ", " + e.node.file() + ":" + std::to_string(e.node.child("at").line()) + ")";
  if (p.structural) {
    if (e.kind == ScenarioEvent::Kind::Delete) {
      if (controller_.taskIndex(e.task) >= 0) {
        controller_.removeTask(e.task);
        log(t, "task '" + e.task + "' removed" + where);
      }
    } else if (controller_.taskIndex(e.task) < 0) {
      for (const ConfigNode& node : scenario_.controller.sequence("tasks", "task"))
        if (node.get<std::string>("name", "") == e.task) {
          const int level = e.insert_level >= 0 ? e.insert_level : controller_.priorities().numLevels();
          controller_.addTask(node, level);
          controller_.task(e.task).reset();
        }
      log(t, "task '" + e.task + "' added" + where);
    }
    ++structure_version_;
    resolveTrajectories();
    return;
  }
  switch (e.kind) {
    case ScenarioEvent::Kind::SetTarget: {
      Task& task = controller_.task(e.task);
      target_ramps_.erase(std::remove_if(target_ramps_.begin(), target_ramps_.end(),
                                         [&](const TargetRamp& r) { return r.task == e.task; }),
                          target_ramps_.end());
      if (e.duration > 0.0)
        target_ramps_.push_back({e.task, task.target(), e.value, VectorX(e.value.size()), t, t + e.duration});
      else
        task.setTarget(e.value);
      trajectories_.erase(std::remove_if(trajectories_.begin(), trajectories_.end(),
                                         [&](const Trajectory& tr) { return tr.task == e.task; }),
                          trajectories_.end());
      if (auto* m = dynamic_cast<MotionTask*>(&task)) {
        const VectorX zero = VectorX::Zero(m->fullDimension());
        m->setReferenceVelocity(zero);
        m->setReferenceAcceleration(zero);
      }
      log(t, "set_target " + e.task + (e.duration > 0.0 ? " over " + fmt(e.duration) + " s" : std::string()) + where);
      break;
    }
    case ScenarioEvent::Kind::Trajectory: {
      trajectories_.erase(std::remove_if(trajectories_.begin(), trajectories_.end(),
                                         [&](const Trajectory& tr) { return tr.task == e.task; }),
                          trajectories_.end());
      Trajectory tr;
      tr.task = e.task;
      Vector3 center = e.center;
      if (!e.has_center) center = controller_.task(e.task).target();
      tr.path = LemniscateTrajectory{center, e.amplitude, e.period, t, e.sinusoid};
      trajectories_.push_back(tr);
      resolveTrajectories();
      log(t, std::string("trajectory ") + (e.sinusoid ? "sinusoid " : "lemniscate ") + e.task + where);
      break;
    }
    case ScenarioEvent::Kind::Transition: {
      const int i = controller_.taskIndex(e.task), j = controller_.taskIndex(e.task_j);
      const bool ok = e.duration > 0.0 ? controller_.solver().scheduleTransition(i, j, e.to, t, t + e.duration)
                                       : controller_.solver().setPriority(i, j, e.to);
      if (ok && ghc_) mirror_.schedule(i, j, e.to, t, t + e.duration);
      log(t, "transition alpha(" + e.task + "," + e.task_j + ") -> " + fmt(e.to) + " over " + fmt(e.duration) + " s" +
                 (ok ? "" : " [ignored: solver '" + std::string(controller_.solver().type()) + "' has no alphas]") +
                 where);
      break;
    }
    case ScenarioEvent::Kind::Enable:
    case ScenarioEvent::Kind::Disable: {
      const bool on = e.kind == ScenarioEvent::Kind::Enable;
      controller_.setConstraintEnabled(e.constraint, on);  // checked in validateEvent
      log(t, std::string(on ? "enable " : "disable ") + e.constraint + where);
      break;
    }
    case ScenarioEvent::Kind::Hierarchy:
      applyHierarchy(e, t);
      log(t, "hierarchy " + phases_.back().name + ": " + phases_.back().hierarchy + " over " + fmt(e.duration) +
                 " s" + where);
      break;
    case ScenarioEvent::Kind::Insert:
    case ScenarioEvent::Kind::Delete: {
      const bool insert = e.kind == ScenarioEvent::Kind::Insert;
      const int i = controller_.taskIndex(e.task);
      if (ghc_ && i >= 0) {
        // Deletion (GHC paper §IV.B.3): alpha_ii 0 -> 1 and alpha_ki -> 0 for
        // every other task k (nobody is projected into the deleted task any
        // more; alpha_ik = 1 - alpha_ki -> 1). alpha_ii = 1 alone would leave
        // the lower tasks projected into the null space of a task that no
        // longer acts. Insertion: alpha_ii 1 -> 0 and the alpha_ki / alpha_ik
        // of the hierarchy in force (a hierarchy event due at the same time,
        // applied after, moves them on from there).
        const double to = insert ? 0.0 : 1.0;
        ghc_deleted_[i] = insert ? 0 : 1;
        if (e.duration > 0.0)
          controller_.solver().scheduleTransition(i, i, to, t, t + e.duration);
        else
          controller_.solver().setPriority(i, i, to);
        mirror_.schedule(i, i, to, t, t + e.duration);
        const std::vector<int> level = levelOfTasks(ghc_levels_);
        for (int k = 0; k < mirror_.numTasks(); ++k)
          if (k != i) moveAlpha(k, i, ghcTargetAlpha(level, k, i), t, e.duration);
        if (insert) controller_.task(i).reset();
        log(t, std::string(insert ? "insert " : "delete ") + e.task + " (alpha_ii -> " + fmt(to) + ", alpha_ki -> " +
                   (insert ? std::string("the hierarchy's") : std::string("0")) + " over " + fmt(e.duration) + " s)" +
                   where);
      } else {
        schedule(t + e.duration, &e, true, p.origin);
        log(t, std::string(insert ? "insert " : "delete ") + e.task + " at t = " + fmt(t + e.duration) + where);
      }
      break;
    }
  }
}

void ScenarioDirector::applyHierarchy(const ScenarioEvent& e, double t) {
  ++hierarchy_events_;
  // Weights: at once (duration 0) or by a cosine ramp over the event's duration.
  for (const auto& [task, w] : e.weights) {
    if (controller_.taskIndex(task) < 0) continue;
    weight_ramps_.erase(std::remove_if(weight_ramps_.begin(), weight_ramps_.end(),
                                       [&](const WeightRamp& r) { return r.task == task; }),
                        weight_ramps_.end());
    if (e.duration > 0.0)
      weight_ramps_.push_back({task, controller_.task(task).weight(), w, t, t + e.duration});
    else
      controller_.setTaskWeight(task, w);
  }
  if (ghc_) {
    const int n = mirror_.numTasks();
    const std::vector<int> level = levelOfTasks(e.levels);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) moveAlpha(i, j, ghcTargetAlpha(level, i, j), t, e.duration);
    ghc_levels_ = e.levels;
  } else {
    // Move every task, in the new order, to a fresh last level (or join the
    // last one for the other tasks of its level): the result is e.levels.
    for (const auto& lvl : e.levels) {
      bool first = true;
      for (const std::string& name : lvl) {
        if (controller_.taskIndex(name) < 0) continue;
        const int levels = controller_.priorities().numLevels();
        controller_.setTaskLevel(name, first ? levels : levels - 1);
        first = false;
      }
    }
    ++structure_version_;
    resolveTrajectories();
  }
  if (!phases_.empty()) phases_.back().t_end = t;
  const std::string name = e.name.empty() ? "phase " + std::to_string(hierarchy_events_) : e.name;
  phases_.push_back({name, hierarchyString(e.levels), t, scenario_.duration});
}

std::vector<int> ScenarioDirector::levelOfTasks(const std::vector<std::vector<std::string>>& levels) const {
  std::vector<int> level(ghc_task_names_.size(), -1);
  for (std::size_t l = 0; l < levels.size(); ++l)
    for (const std::string& name : levels[l]) {
      const auto it = std::find(ghc_task_names_.begin(), ghc_task_names_.end(), name);
      if (it != ghc_task_names_.end()) level[it - ghc_task_names_.begin()] = static_cast<int>(l);
    }
  return level;
}

double ScenarioDirector::ghcTargetAlpha(const std::vector<int>& level, int i, int j) const {
  if (i == j) return ghc_deleted_[i] ? 1.0 : 0.0;
  if (ghc_deleted_[j] && !ghc_deleted_[i]) return 0.0;
  if (ghc_deleted_[i] && !ghc_deleted_[j]) return 1.0;
  return PriorityMirror::strictAlpha(level, i, j);
}

void ScenarioDirector::moveAlpha(int i, int j, double target, double t, double duration) {
  if (target == mirror_.target(i, j)) return;
  if (duration > 0.0)
    controller_.solver().scheduleTransition(i, j, target, t, t + duration);
  else
    controller_.solver().setPriority(i, j, target);
  mirror_.schedule(i, j, target, t, t + duration);
}

void ScenarioDirector::finish(double t_end) {
  if (!phases_.empty()) phases_.back().t_end = t_end;
}

}  // namespace hierarch::sandbox
