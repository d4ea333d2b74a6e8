#pragma once
// The task-sequencing state machine (docs/sequencing.md): the seed's
// reach -> contact -> push -> release (Nori's S1 ... S5). Each state fires
// controller events when it is entered (a new hierarchy, targets, contacts,
// insertions and deletions, at times relative to the entry); its transitions
// fire on time, on a measured signal crossing a threshold (a contact force
// the application feeds each period), or on a task's error staying below a
// bound for a while. In YAML:
//
//   sequence:
//     signals: [right_hand_force]          # optional: also declared by use
//     states:
//       - name: reach
//         on_enter:
//           - {set_target: {task: hand, value: [0.4, 0, 0.3], duration: 1}}
//         transitions:
//           - {to: push, when: {task: hand, error_below: 0.005, for: 0.1}}
//           - {to: push, when: {signal: right_hand_force, above: 2}}
//           - {to: release, after: 5}
//       - name: push
//         on_enter:
//           - {enable: {constraint: right_hand}}
//           - {hierarchy: {levels: [[push], [hand], [posture]], duration: 0.08}}
//
// The application, once per period before Controller::update: setSignal()
// for its measurements, then step(controller, t). The first transition that
// holds fires (one per period). Applying events may allocate (they change the
// controller's structure); a period without a transition or a due event does
// not.
#include <functional>
#include <string>
#include <vector>

#include "hierarch/sequencing/event_timeline.hpp"

namespace hierarch {

struct SequencerTransition {
  enum class Kind { After, Signal, Converged, Custom };
  Kind kind = Kind::After;
  std::string to;
  int target = -1;           ///< index of the state `to`
  double after = 0.0;        ///< After: seconds in the state
  int signal = -1;           ///< Signal: index; Custom: the flag index
  bool above = true;         ///< Signal: above (true) or below the threshold
  double threshold = 0.0;
  std::string task;          ///< Converged: the task whose error must stay below `threshold`
  double hold = 0.0;         ///< Converged: for this long (s)
  std::string custom;        ///< Custom: the condition's key
  ConfigNode node;           ///< the transition's YAML (Custom: its body is node.child(custom))
};

struct SequencerState {
  std::string name;
  std::vector<ControllerEvent> on_enter;
  std::vector<SequencerTransition> transitions;
  ConfigNode node;
};

class TaskSequencer {
 public:
  struct Options {
    /// Event kinds the application handles itself (ControllerEvent::Kind::Custom).
    std::vector<std::string> custom_events;
    /// Transition keys the application evaluates itself (setFlag each period).
    std::vector<std::string> custom_conditions;
  };

  /// Parses `sequence:` (a map with `states`, optional `signals`) or a plain
  /// list of states. Throws ConfigError (file:line) on structural mistakes.
  static TaskSequencer fromConfig(const ConfigNode& sequence, const Options& options = {});
  TaskSequencer() = default;
  TaskSequencer(TaskSequencer&&) = default;  // keeps the events' and transitions' addresses
  TaskSequencer& operator=(TaskSequencer&&) = default;
  TaskSequencer(const TaskSequencer&) = delete;
  TaskSequencer& operator=(const TaskSequencer&) = delete;

  /// Checks every name against the controller and enters the first state at
  /// t (its events fire from the next step on).
  void start(Controller& controller, double t);
  /// Once per period, before Controller::update: takeTransition, then fireDue.
  void step(Controller& controller, double t) {
    takeTransition(controller, t);
    fireDue(controller, t);
  }
  /// The first transition of the current state that holds, if any.
  bool takeTransition(Controller& controller, double t);
  /// The current state's events due at t.
  int fireDue(Controller& controller, double t) { return timeline_.fireDue(controller, t, on_event); }

  int signalIndex(const std::string& name) const;  ///< -1 when undeclared
  void setSignal(int index, double value) { signals_[static_cast<std::size_t>(index)] = value; }
  /// Custom conditions: one flag per custom transition, in customTransitions() order.
  const std::vector<const SequencerTransition*>& customTransitions() const { return custom_; }
  void setFlag(int index, bool value) { flags_[static_cast<std::size_t>(index)] = value ? 1 : 0; }

  /// Told of every state entered and every event fired (Custom events
  /// included: the application applies those from here).
  std::function<void(double t, const std::string& state)> on_state;
  EventTimeline::Listener on_event;

  const std::vector<SequencerState>& states() const { return states_; }
  int currentState() const { return current_; }
  const std::string& currentStateName() const;
  double enteredAt() const { return entered_; }

 private:
  void enter(int state, double t);
  bool holds(Controller& controller, SequencerTransition& tr, double t);

  std::vector<SequencerState> states_;
  std::vector<std::string> signal_names_;
  std::vector<double> signals_;
  std::vector<char> flags_;
  std::vector<const SequencerTransition*> custom_;
  std::vector<double> below_since_;  ///< per transition (flattened): when a Converged condition started holding
  std::vector<int> first_transition_;  ///< per state: its first index in below_since_
  EventTimeline timeline_;
  int current_ = -1;
  double entered_ = 0.0;
};

}  // namespace hierarch
