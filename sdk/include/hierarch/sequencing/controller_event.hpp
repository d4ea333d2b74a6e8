#pragma once
// One run-time change of a Controller, as written in YAML (docs/sequencing.md):
//
//   {at: 1.0, hierarchy: {levels: [[elbow], [end_effector], [posture]], duration: 1, weights: {elbow: 1}}}
//   {at: 2.0, set_target: {task: end_effector, value: [0.4, 0, 0.5], duration: 0.5}}
//   {at: 2.0, weight: {task: posture, value: 1.0e-3, duration: 1}}
//   {at: 3.0, transition: {task_i: elbow, task_j: end_effector, to: 1, duration: 1}}   # GHC alpha_ij
//   {at: 4.0, delete: {task: elbow, duration: 0.5}}     {insert: {task: elbow, duration: 0.5}}
//   {at: 5.0, enable: {constraint: left_hand}}          {disable: {constraint: left_hand}}
//
// `at` is absolute in a timeline, relative to the state's entry in a
// TaskSequencer state. Kinds the SDK does not know are refused unless the
// application lists them as custom kinds (the sandbox's `trajectory`); it
// handles those itself.
#include <map>
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/controller.hpp"

namespace hierarch {

struct ControllerEvent {
  enum class Kind { SetTarget, Weight, Transition, Hierarchy, Insert, Delete, Enable, Disable, Custom };
  Kind kind = Kind::SetTarget;
  double at = 0.0;
  ConfigNode node;   ///< The whole entry (for errors and file:line in logs).
  ConfigNode body;   ///< The kind's map.
  std::string custom;  ///< Custom: the kind's key.
  std::string task, task_j, constraint;
  std::string name;  ///< hierarchy: the phase name ("" when not given)
  VectorX value;     ///< set_target
  double number = 0.0;  ///< weight: the weight; transition: alpha
  double duration = 0.0;
  Levels levels;
  std::map<std::string, double> weights;
};

/// The kind's YAML key ("set_target", ..., or the custom key).
const char* eventKindName(const ControllerEvent& e);

/// Parses one entry; `relative`: `at` defaults to 0 (a state's on_enter).
/// Throws ConfigError (file:line) on any structural mistake.
ControllerEvent parseControllerEvent(const ConfigNode& entry, bool relative,
                                     const std::vector<std::string>& custom_kinds = {});

/// Checks the event's names and sizes against the controller (ConfigError at
/// the event's file:line): tasks, constraints that can be switched, target sizes.
void checkControllerEvent(const ControllerEvent& e, Controller& controller);

/// Applies the event at time t through the Controller's run-time API
/// (Custom events are not applied). Returns a one-line description for logs.
std::string applyControllerEvent(const ControllerEvent& e, Controller& controller, double t);

}  // namespace hierarch
