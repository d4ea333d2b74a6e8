#include "hierarch/sequencing/task_sequencer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hierarch/config/closest_name.hpp"

namespace hierarch {
namespace {

int declare(std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  names.push_back(name);
  return static_cast<int>(names.size()) - 1;
}

SequencerTransition parseTransition(const ConfigNode& t, const TaskSequencer::Options& options,
                                    std::vector<std::string>& signals) {
  if (!t.isMap()) t.fail("a transition must be a map {to, after | when | <custom condition>}");
  SequencerTransition tr;
  tr.node = t;
  tr.to = t.get<std::string>("to");
  std::vector<std::string> kinds;
  for (const char* k : {"after", "when"})
    if (t.has(k)) kinds.push_back(k);
  for (const std::string& k : options.custom_conditions)
    if (t.has(k)) kinds.push_back(k);
  if (kinds.size() != 1) {
    t.checkNoUnknownKeys();
    t.fail("a transition needs exactly one condition: 'after: s', 'when: {signal, above | below}', "
           "'when: {task, error_below, for}'" + std::string(options.custom_conditions.empty() ? "" : " or a custom one"));
  }
  const std::string kind = kinds[0];
  if (kind == "after") {
    tr.kind = SequencerTransition::Kind::After;
    tr.after = t.get<double>("after");
    if (!(tr.after >= 0.0) || !std::isfinite(tr.after)) t.failAt("after", "must be finite and >= 0");
  } else if (kind == "when") {
    const ConfigNode w = t.child("when", t.context() + ": when");
    if (!w.isMap()) t.failAt("when", "expected {signal: NAME, above: X} or {task: NAME, error_below: X, for: S}");
    if (w.has("signal")) {
      tr.kind = SequencerTransition::Kind::Signal;
      tr.signal = declare(signals, w.get<std::string>("signal"));
      const bool above = w.has("above"), below = w.has("below");
      if (above == below) w.fail("a signal condition needs exactly one of 'above' and 'below'");
      tr.above = above;
      tr.threshold = w.get<double>(above ? "above" : "below");
      if (!std::isfinite(tr.threshold)) w.failAt(above ? "above" : "below", "must be finite");
    } else if (w.has("task")) {
      tr.kind = SequencerTransition::Kind::Converged;
      tr.task = w.get<std::string>("task");
      tr.threshold = w.get<double>("error_below");
      if (!(tr.threshold > 0.0) || !std::isfinite(tr.threshold)) w.failAt("error_below", "must be finite and > 0");
      tr.hold = w.get<double>("for", 0.0);
      if (!(tr.hold >= 0.0) || !std::isfinite(tr.hold)) w.failAt("for", "must be finite and >= 0");
    } else {
      w.fail("expected 'signal' (a measured value) or 'task' (its error converging)");
    }
    w.checkNoUnknownKeys();
  } else {
    tr.kind = SequencerTransition::Kind::Custom;
    tr.custom = kind;
    t.child(kind);  // read by the application
  }
  t.checkNoUnknownKeys();
  return tr;
}

// The list of states: `sequence` itself, or its `states` (declared signals into `signals`).
ConfigNode stateList(const ConfigNode& sequence, std::vector<std::string>& signals) {
  if (!sequence.isMap()) return sequence;
  if (sequence.has("signals")) {
    const ConfigNode names = sequence.child("signals");
    if (!names.isSequence()) sequence.failAt("signals", "expected a list of signal names");
    for (const YAML::Node& n : names.yaml()) {
      if (!n.IsScalar()) sequence.failAt("signals", "expected a list of signal names");
      declare(signals, n.Scalar());
    }
  }
  const ConfigNode list = sequence.child("states", "states");
  if (!list.valid()) sequence.fail("missing required key 'states'");
  sequence.checkNoUnknownKeys();
  return list;
}

}  // namespace

TaskSequencer TaskSequencer::fromConfig(const ConfigNode& sequence, const Options& options) {
  TaskSequencer s;
  const ConfigNode list = stateList(sequence, s.signal_names_);
  if (!list.isSequence() || list.yaml().size() == 0) list.fail("expected a non-empty list of states");
  int index = 0;
  for (const YAML::Node& y : list.yaml()) {
    const ConfigNode st(y, list.file(), "state " + std::to_string(index++));
    if (!st.isMap()) st.fail("a state must be a map {name, on_enter, transitions}");
    SequencerState state;
    state.node = st;
    state.name = st.get<std::string>("name");
    const ConfigNode named = st.withContext("state '" + state.name + "'");
    for (const SequencerState& other : s.states_)
      if (other.name == state.name) named.failAt("name", "duplicate state name '" + state.name + "'");
    for (const ConfigNode& e : named.sequence("on_enter", "state '" + state.name + "': event"))
      state.on_enter.push_back(parseControllerEvent(e, true, options.custom_events));
    for (const ConfigNode& t : named.sequence("transitions", "state '" + state.name + "': transition"))
      state.transitions.push_back(parseTransition(t, options, s.signal_names_));
    named.checkNoUnknownKeys();
    s.states_.push_back(std::move(state));
  }
  std::vector<std::string> names;
  for (const SequencerState& st : s.states_) names.push_back(st.name);
  int flat = 0;
  for (SequencerState& st : s.states_) {
    s.first_transition_.push_back(flat);
    for (SequencerTransition& tr : st.transitions) {
      const auto it = std::find(names.begin(), names.end(), tr.to);
      if (it == names.end()) tr.node.failAt("to", "unknown state '" + tr.to + "'" + closestNameSuffix(tr.to, names));
      tr.target = static_cast<int>(it - names.begin());
      if (tr.kind == SequencerTransition::Kind::Custom) {
        tr.signal = static_cast<int>(s.custom_.size());
        s.custom_.push_back(&tr);
      }
      ++flat;
    }
  }
  s.signals_.assign(s.signal_names_.size(), std::numeric_limits<double>::quiet_NaN());
  s.flags_.assign(s.custom_.size(), 0);
  s.below_since_.assign(static_cast<std::size_t>(flat), std::numeric_limits<double>::quiet_NaN());
  std::size_t events = 0;
  for (const SequencerState& st : s.states_) events += st.on_enter.size();
  s.timeline_.reserve(events);
  return s;
}

int TaskSequencer::signalIndex(const std::string& name) const {
  const auto it = std::find(signal_names_.begin(), signal_names_.end(), name);
  return it == signal_names_.end() ? -1 : static_cast<int>(it - signal_names_.begin());
}

const std::string& TaskSequencer::currentStateName() const {
  static const std::string none;
  return current_ < 0 ? none : states_[static_cast<std::size_t>(current_)].name;
}

void TaskSequencer::start(Controller& controller, double t) {
  for (const SequencerState& st : states_) {
    for (const ControllerEvent& e : st.on_enter) checkControllerEvent(e, controller);
    for (const SequencerTransition& tr : st.transitions)
      if (tr.kind == SequencerTransition::Kind::Converged && controller.taskIndex(tr.task) < 0)
        tr.node.child("when").failAt("task", "unknown task '" + tr.task + "'");
  }
  enter(0, t);
}

void TaskSequencer::enter(int state, double t) {
  current_ = state;
  entered_ = t;
  const SequencerState& s = states_[static_cast<std::size_t>(state)];
  const int first = first_transition_[static_cast<std::size_t>(state)];
  for (std::size_t k = 0; k < s.transitions.size(); ++k)
    below_since_[static_cast<std::size_t>(first) + k] = std::numeric_limits<double>::quiet_NaN();
  if (on_state) on_state(t, s.name);
  timeline_.clear();  // events of the state left and not yet due are dropped
  for (const ControllerEvent& e : s.on_enter) timeline_.schedule(t + e.at, &e);
}

bool TaskSequencer::holds(Controller& controller, SequencerTransition& tr, double t) {
  switch (tr.kind) {
    case SequencerTransition::Kind::After: return t - entered_ >= tr.after - 1e-9;
    case SequencerTransition::Kind::Signal: {
      const double v = signals_[static_cast<std::size_t>(tr.signal)];
      return tr.above ? v > tr.threshold : v < tr.threshold;  // NaN (never fed) holds neither
    }
    case SequencerTransition::Kind::Custom: return flags_[static_cast<std::size_t>(tr.signal)] != 0;
    case SequencerTransition::Kind::Converged: {
      const int task = controller.taskIndex(tr.task);
      const Command& last = controller.lastCommand();
      const std::size_t k = static_cast<std::size_t>(first_transition_[static_cast<std::size_t>(current_)]) +
                            static_cast<std::size_t>(&tr - states_[static_cast<std::size_t>(current_)].transitions.data());
      const bool below = task >= 0 && task < static_cast<int>(last.tasks.size()) && isSolved(last.status) &&
                         last.tasks[static_cast<std::size_t>(task)].error < tr.threshold;
      if (!below) {
        below_since_[k] = std::numeric_limits<double>::quiet_NaN();
        return false;
      }
      if (std::isnan(below_since_[k])) below_since_[k] = t;
      return t - below_since_[k] >= tr.hold - 1e-9;
    }
  }
  return false;
}

bool TaskSequencer::takeTransition(Controller& controller, double t) {
  if (current_ < 0) return false;
  SequencerState& s = states_[static_cast<std::size_t>(current_)];
  for (SequencerTransition& tr : s.transitions)
    if (holds(controller, tr, t)) {
      enter(tr.target, t);
      return true;
    }
  return false;
}

}  // namespace hierarch
