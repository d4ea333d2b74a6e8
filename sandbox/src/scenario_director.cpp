#include "hierarch/sandbox/scenario_director.hpp"

#include <algorithm>

namespace hierarch::sandbox {

ScenarioDirector::ScenarioDirector(const Scenario& scenario, Controller& controller, const SimulationWorld& world,
                                   const NormalForceSource& forces)
    : scenario_(scenario), controller_(controller), forces_(forces) {
  num_tasks_ = controller.numTasks();
  for (const ScenarioEvent& e : scenario.timeline) {
    checkControllerEvent(e, controller);
    if (e.kind == ControllerEvent::Kind::Custom) {
      const TrajectorySpec spec = trajectoryOf(e);
      Task& task = controller.task(spec.task);
      if (dynamic_cast<MotionTask*>(&task) == nullptr || task.targetSize() != 3)
        e.body.failAt("task", "task '" + spec.task + "' is not a position task (a trajectory needs a 3-number target)");
    }
  }
  trajectories_.reserve(8);
  timeline_.reserve(scenario.timeline.size());
  for (const ScenarioEvent& e : scenario.timeline) timeline_.schedule(e.at, &e);
  const bool hierarchy_at_zero =
      std::any_of(scenario.timeline.begin(), scenario.timeline.end(),
                  [](const ScenarioEvent& e) { return e.kind == ControllerEvent::Kind::Hierarchy && e.at <= 0.0; });
  if (!hierarchy_at_zero) phases_.push_back({"initial", hierarchyString(controller.levels()), 0.0, scenario.duration});

  has_states_ = scenario.states_node.valid();
  if (!has_states_) return;
  sequencer_ = TaskSequencer::fromConfig(scenario.states_node, scenarioSequencerOptions());
  for (const SequencerTransition* tr : sequencer_.customTransitions()) {
    const ConfigNode c = tr->node.child(tr->custom, tr->node.context() + ": " + tr->custom);
    const ContactCondition cond = contactConditionOf(c, "force_above");
    ContactTransition x;
    x.force_above = cond.force_above;
    x.link = world.robotContactLink(cond.frame);
    if (x.link < -1) c.failAt("frame", "unknown robot frame '" + cond.frame + "'");
    x.object = world.objectIndex(cond.object);
    if (x.object < 0) c.failAt("object", "unknown scene object '" + cond.object + "'");
    contacts_.push_back(x);
  }
  sequencer_.on_state = [this](double t, const std::string& state) {
    events_.push_back({t, "state '" + state + "'"});
  };
  sequencer_.on_event = [this](double t, const ControllerEvent& e, const std::string& text) {
    onEvent(t, e, text, "state '" + sequencer_.currentStateName() + "'");
  };
  sequencer_.start(controller, 0.0);
}

std::string ScenarioDirector::hierarchyString(const Levels& levels) {
  std::string out;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    if (l > 0) out += "\u25B7";
    for (std::size_t k = 0; k < levels[l].size(); ++k) out += (k > 0 ? "," : "") + levels[l][k];
  }
  return out;
}

void ScenarioDirector::beforeUpdate(double t) {
  if (has_states_) {
    for (std::size_t k = 0; k < contacts_.size(); ++k)
      sequencer_.setFlag(static_cast<int>(k),
                         forces_.normalContactForce(contacts_[k].link, contacts_[k].object) > contacts_[k].force_above);
    sequencer_.takeTransition(controller_, t);
  }
  // The timeline's events due now, then the state's (the order of the events' scheduling).
  timeline_.fireDue(controller_, t, [this](double at, const ControllerEvent& e, const std::string& text) {
    onEvent(at, e, text, "timeline");
  });
  if (has_states_) sequencer_.fireDue(controller_, t);
  for (Trajectory& tr : trajectories_) {
    if (tr.motion == nullptr) continue;
    tr.path.evaluate(t, p_, v_, a_);
    tr.motion->setTarget(p_);
    tr.motion->setReferenceVelocity(v_);
    tr.motion->setReferenceAcceleration(a_);
  }
}

void ScenarioDirector::onEvent(double t, const ControllerEvent& e, const std::string& text, const std::string& origin) {
  const std::string where = " (" + origin + ", " + e.node.file() + ":" + std::to_string(e.node.line()) + ")";
  switch (e.kind) {
    case ControllerEvent::Kind::Custom:
      startTrajectory(e, t);
      events_.push_back({t, std::string("trajectory ") + (trajectoryOf(e).sinusoid ? "sinusoid " : "lemniscate ") +
                                trajectoryOf(e).task + where});
      return;
    case ControllerEvent::Kind::SetTarget:  // a set-point ends a trajectory of the task
      trajectories_.erase(std::remove_if(trajectories_.begin(), trajectories_.end(),
                                         [&](const Trajectory& tr) { return tr.task == e.task; }),
                          trajectories_.end());
      break;
    case ControllerEvent::Kind::Hierarchy: {
      ++hierarchy_events_;
      if (!phases_.empty()) phases_.back().t_end = t;
      const std::string name = e.name.empty() ? "phase " + std::to_string(hierarchy_events_) : e.name;
      phases_.push_back({name, hierarchyString(e.levels), t, scenario_.duration});
      ++structure_version_;
      break;
    }
    case ControllerEvent::Kind::Insert:
    case ControllerEvent::Kind::Delete: ++structure_version_; break;
    default: break;
  }
  if (controller_.numTasks() != num_tasks_) {
    num_tasks_ = controller_.numTasks();
    resolveTrajectories();
  }
  events_.push_back({t, text + where});
}

void ScenarioDirector::startTrajectory(const ControllerEvent& e, double t) {
  const TrajectorySpec spec = trajectoryOf(e);
  trajectories_.erase(std::remove_if(trajectories_.begin(), trajectories_.end(),
                                     [&](const Trajectory& tr) { return tr.task == spec.task; }),
                      trajectories_.end());
  Trajectory tr;
  tr.task = spec.task;
  const Vector3 center = spec.has_center ? spec.center : Vector3(controller_.task(spec.task).target());
  tr.path = LemniscateTrajectory{center, spec.amplitude, spec.period, t, spec.sinusoid};
  trajectories_.push_back(tr);
  resolveTrajectories();
}

void ScenarioDirector::resolveTrajectories() {
  for (Trajectory& tr : trajectories_) {
    const int index = controller_.taskIndex(tr.task);
    tr.motion = index >= 0 ? dynamic_cast<MotionTask*>(&controller_.task(index)) : nullptr;
  }
}

void ScenarioDirector::finish(double t_end) {
  if (!phases_.empty()) phases_.back().t_end = t_end;
}

}  // namespace hierarch::sandbox
