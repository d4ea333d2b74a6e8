#pragma once
// A closed-loop scenario (docs/sandbox.md): the controller configuration, the
// simulated scene, and what happens when — a timeline of events and a small
// finite-state machine whose states fire events on entry. loadScenario()
// checks the file's own structure (keys, types); names that need the
// controller or the scene (tasks, frames, objects) are checked by the
// ScenarioDirector, and every error is a ConfigError "file:line: ...".
#include <map>
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/sequencing/task_sequencer.hpp"
#include "hierarch/sandbox/push_sequence.hpp"
#include "hierarch/sandbox/robot_collider.hpp"
#include "hierarch/sandbox/scene_object.hpp"
#include "hierarch/sandbox/yaml_overrides.hpp"

namespace hierarch::sandbox {

/// A timeline or on_enter event: the SDK's ControllerEvent
/// (hierarch/sequencing/controller_event.hpp), plus the sandbox's own kind
/// `trajectory` (ControllerEvent::Kind::Custom, read by trajectoryOf()).
using ScenarioEvent = ControllerEvent;

/// `trajectory: {task, type: lemniscate | sinusoid, center, amplitude, period}`.
struct TrajectorySpec {
  Vector3 center = Vector3::Zero(), amplitude = Vector3::Zero();
  double period = 1.0;
  bool sinusoid = false;   ///< type sinusoid
  bool has_center = true;  ///< sinusoid without `center`: the task's target at the event
  std::string task;
};
/// Reads (and checks) a `trajectory` event's body.
TrajectorySpec trajectoryOf(const ScenarioEvent& e);

/// `on_contact: {frame, object, force_above}` (a custom transition of the
/// sequencer, evaluated by the sandbox), and the `force_reference` /
/// `obstacle` sections' {frame, object, value}.
struct ContactCondition {
  std::string frame, object;
  double force_above = 0.0;
};
ContactCondition contactConditionOf(const ConfigNode& node, const std::string& value_key);

/// A foot of a balancing scenario: its sole frame (z out of the sole), the
/// rectangle's size [x, y] and its centre in the frame (default the origin).
struct FootSpec {
  std::string frame;
  double size_x = 0.0, size_y = 0.0;
  double center_x = 0.0, center_y = 0.0;  ///< `center:` the rectangle's centre in the sole frame (default its origin)
  ConfigNode node;
};

/// `force_tasks:` entry: Bullet's normal contact force between `frame`'s link
/// and `object`, fed every period to the force task `task`
/// (Task::setMeasurement) and scored (force_rms_error, ...).
struct ForceTaskSpec {
  std::string task, frame, object;
  double settle = 0.3;  ///< s after a task's last alpha change before its error counts as steady
  double filter = 0.005;  ///< time constant (s) of the first-order low-pass on Bullet's force (0: none)
  /// `states`: the error counts only while the state machine is in one of these (empty: always).
  std::vector<std::string> states;
  ConfigNode node;
};

/// `wrench_estimation: {contacts: [...]}` entry: one contact of the joint
/// estimate (every F/T sensor of `ft_sensors`), compared with Bullet's contact
/// force between `frame`'s link and `object`.
struct EstimationContactSpec {
  std::string frame, type = "force", object;
  ConfigNode node;
};

/// `arm_force_regulation:` entry: Bullet's normal force between `frame`'s link
/// and `object` against the set value (N), from `settle` s after its first contact.
struct ArmForceSpec {
  std::string frame, object;
  double value = 0.0, settle = 0.5;
  ConfigNode node;
};

/// The longest scenario (`duration:` or --duration), in simulated seconds
/// (docs/sandbox.md): the papers' scenarios run 10-40 s; a typo such as 1e6
/// must not run for days.
constexpr double kMaxScenarioDuration = 600.0;
/// The most Bullet steps per control period `physics_substeps:` may ask for.
constexpr int kMaxPhysicsSubsteps = 100;
/// The deepest priority level an `insert` event may name (-1: a new lowest level).
constexpr int kMaxScenarioLevel = 1000;

struct Scenario {
  std::string file;
  std::string name;           ///< `name:` or the file's stem
  ConfigNode controller;      ///< The controller configuration (robot.gravity set to 0 when gravity is off)
  double duration = 1.0;
  bool gravity = true;
  bool end_stops = true;      ///< `end_stops:` Bullet joint limits at the URDF's (SimulationOptions::joint_end_stops)
  int physics_substeps = 1;   ///< `physics_substeps:` Bullet steps per control period (SimulationOptions::substeps)
  std::vector<SceneObjectSpec> scene;
  std::vector<ScenarioEvent> timeline;  ///< Sorted by `at` (stable).
  /// The state machine (the SDK's TaskSequencer, docs/sequencing.md): its
  /// YAML and the states it parses to (the first one is the initial state).
  ConfigNode states_node;
  std::vector<SequencerState> states;
  bool has_force_reference = false;
  ContactCondition force_reference;     ///< frame, object; force_above holds the reference value (N)
  double force_settle = 0.0;            ///< `settle`: s after the first contact before the force error counts
  ConfigNode force_reference_node;
  bool has_obstacle = false;            ///< `obstacle: {frame, object}` (a plane of the scene)
  std::string obstacle_frame, obstacle_object;
  ConfigNode obstacle_node;
  /// `ft_sensors: [fixed joints]`: Bullet F/T readings logged as ft_<joint>_{fx..mz}.
  std::vector<std::string> ft_sensors;
  ConfigNode ft_sensors_node;
  /// `wrench_estimation: {sensor, contact_frame, type, object, settle}`: ContactWrenchEstimator
  /// on the Bullet readings against Bullet's contact force (wrench_estimation_rms_error).
  bool has_wrench_estimation = false;
  std::string estimation_sensor, estimation_frame, estimation_type = "force", estimation_object;
  double estimation_settle = 0.0;  ///< s after the first contact before the error counts
  ConfigNode wrench_estimation_node;
  /// The list form `wrench_estimation: {contacts: [{frame, type, object}], settle}`
  /// (several contacts estimated together from all `ft_sensors`); empty: the single form.
  std::vector<EstimationContactSpec> estimation_contacts;
  std::vector<ArmForceSpec> arm_forces;  ///< `arm_force_regulation:` (arm_force_rms_error)
  std::vector<ForceTaskSpec> force_tasks;  ///< `force_tasks:` measured forces fed to force tasks
  std::vector<FootSpec> feet;           ///< `feet:` (balancing metrics when not empty)
  std::string com_task = "com";         ///< `com_task:` the CoM task of the balancing metrics
  std::string tracked_frame;            ///< `ee_frame:` for the path plot ("" = first cartesian task's frame)
  /// `robot_colliders:` primitives attached to the robot's links (robot_collider.hpp).
  std::vector<RobotColliderSpec> robot_colliders;
  PushSequence pushes;  ///< `pushes:` external pushes on a link and their judgement (push_sequence.hpp)
  ConfigNode root;
};

/// The sequencer options of scenarios: custom event `trajectory`, custom condition `on_contact`.
TaskSequencer::Options scenarioSequencerOptions();

/// Throws ConfigError (file:line: what) on any structural mistake.
/// `overrides` (yaml_overrides.hpp) are applied to the parsed trees first:
/// `scenario.*` to the file's, `controller.*` to its controller's (an
/// OverrideError when a path does not fit).
Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides = {});
Scenario parseScenario(const ConfigNode& root, const std::vector<YamlOverride>& controller_overrides = {});

}  // namespace hierarch::sandbox
