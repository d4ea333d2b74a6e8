// loadScenario / parseScenario: the scenario YAML (docs/sandbox.md) into a Scenario.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "hierarch/sandbox/scenario.hpp"

namespace hierarch::sandbox {
namespace {

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

double positive(const ConfigNode& node, const std::string& key, double fallback, bool allow_zero) {
  const double x = node.get<double>(key, fallback);
  if (!std::isfinite(x)) node.failAt(key, "must be a finite number, got " + fmt(x));
  if (!(allow_zero ? x >= 0.0 : x > 0.0)) node.failAt(key, std::string("must be ") + (allow_zero ? ">= 0" : "> 0") + ", got " + fmt(x));
  return x;
}

/// The `type` of an estimated contact: force (default) or wrench.
std::string estimationContactType(const ConfigNode& node) {
  const std::string type = node.get<std::string>("type", "force");
  if (type != "force" && type != "wrench") node.failAt("type", "unknown contact type '" + type + "'; known: force, wrench");
  return type;
}

SceneObjectSpec parseObject(const ConfigNode& node) {
  if (!node.isMap()) node.fail("a scene object must be a map with 'name' and 'type'");
  SceneObjectSpec s;
  s.line = node.line();
  s.name = node.get<std::string>("name");
  const ConfigNode named = node.withContext("scene object '" + s.name + "'");
  const std::string type = named.get<std::string>("type");
  s.collision = named.get<bool>("collision", true);
  s.friction = positive(named, "friction", 0.8, true);
  if (type == "plane") {
    s.type = SceneObjectSpec::Type::Plane;
    s.normal = named.vector("normal", 3, Vector3::UnitZ());
    if (s.normal.norm() < 1e-12) named.failAt("normal", "must not be zero");
    s.normal.normalize();
    s.offset = named.get<double>("offset", 0.0);
  } else if (type == "box") {
    s.type = SceneObjectSpec::Type::Box;
    s.size = named.vector("size", 3);
    if (!(s.size.minCoeff() > 0.0)) named.failAt("size", "every extent must be > 0");
    const VectorX pose = named.vector("pose", -1);
    if (pose.size() != 3 && pose.size() != 7)
      named.failAt("pose", "expected [x y z] or [x y z qx qy qz qw], got " + std::to_string(pose.size()) + " numbers");
    s.pose.translation = pose.head<3>();
    if (pose.size() == 7) {
      const Eigen::Quaterniond q(pose[6], pose[3], pose[4], pose[5]);
      if (q.norm() < 1e-9) named.failAt("pose", "the quaternion must not be zero");
      s.pose.rotation = q.normalized().toRotationMatrix();
    }
  } else if (type == "spring_table") {
    s.type = SceneObjectSpec::Type::SpringTable;
    SpringTableSpec& t = s.table;
    const VectorX base = named.vector("position", -1, VectorX::Zero(2));
    if (base.size() != 2 && base.size() != 3) named.failAt("position", "expected [x y] or [x y z]");
    t.base.head<2>() = base.head<2>();
    t.base.z() = base.size() == 3 ? base[2] : 0.0;
    t.rest_height = positive(named, "rest_height", t.rest_height, false);
    t.initial_height = named.has("initial_height") ? positive(named, "initial_height", 0.0, false) : -1.0;
    t.top_size = named.vector("top_size", 3, t.top_size);
    if (!(t.top_size.minCoeff() > 0.0)) named.failAt("top_size", "every extent must be > 0");
    t.top_mass = positive(named, "top_mass", t.top_mass, false);
    t.stiffness = positive(named, "stiffness", t.stiffness, false);
    t.damping = positive(named, "damping", t.damping, true);
  } else {
    named.failAt("type", "unknown scene object type '" + type + "'; known: plane, box, spring_table");
  }
  named.checkNoUnknownKeys();
  return s;
}

ConfigNode controllerConfig(const ConfigNode& root, bool gravity, const std::vector<YamlOverride>& overrides) {
  const ConfigNode c = root.child("controller", "controller");
  if (!c.valid()) root.fail("missing required key 'controller' (a controller YAML path or an inline mapping)");
  ConfigNode config;
  if (c.isScalar()) {
    std::filesystem::path path = root.get<std::string>("controller");
    if (path.is_relative()) path = std::filesystem::path(root.directory()) / path;
    try {
      config = ConfigNode::loadFile(path.lexically_normal().string());
    } catch (const ConfigError& e) {
      root.failAt("controller", e.what());
    }
  } else if (c.isMap()) {
    config = ConfigNode(c.yaml(), root.file(), "");
  } else {
    root.failAt("controller", "expected a file path or a mapping");
  }
  for (const YamlOverride& o : overrides) applyOverride(config.yaml(), o, config.file());
  if (!gravity) {
    YAML::Node yaml = config.yaml();
    if (yaml.IsMap() && yaml["robot"].IsMap() && !yaml["robot"]["gravity"].IsDefined()) {
      YAML::Node zero(YAML::NodeType::Sequence);
      zero.push_back(0.0);
      zero.push_back(0.0);
      zero.push_back(0.0);
      yaml["robot"]["gravity"] = zero;
    }
  }
  return config;
}

}  // namespace

TaskSequencer::Options scenarioSequencerOptions() {
  TaskSequencer::Options o;
  o.custom_events = {"trajectory"};
  o.custom_conditions = {"on_contact"};
  return o;
}

ContactCondition contactConditionOf(const ConfigNode& node, const std::string& value_key) {
  if (!node.isMap()) node.fail("expected a map {frame, object, " + value_key + "}");
  ContactCondition c;
  c.frame = node.get<std::string>("frame");
  c.object = node.get<std::string>("object");
  c.force_above = node.get<double>(value_key, 0.0);
  node.checkNoUnknownKeys();
  return c;
}

TrajectorySpec trajectoryOf(const ScenarioEvent& e) {
  const ConfigNode& body = e.body;
  TrajectorySpec t;
  t.task = body.get<std::string>("task");
  const std::string type = body.get<std::string>("type", "lemniscate");
  if (type != "lemniscate" && type != "sinusoid")
    body.failAt("type", "unknown trajectory type '" + type + "'; known: lemniscate, sinusoid");
  t.sinusoid = type == "sinusoid";
  t.has_center = !t.sinusoid || body.has("center");
  if (t.has_center) t.center = body.vector("center", 3);
  t.amplitude = body.vector("amplitude", 3);
  t.period = positive(body, "period", 1.0, false);
  body.checkNoUnknownKeys();
  return t;
}

Scenario parseScenario(const ConfigNode& root, const std::vector<YamlOverride>& controller_overrides) try {  // yaml-cpp errors of direct tree walks: file:line
  if (!root.isMap()) root.fail("a scenario must be a map (controller, duration, gravity, scene, timeline, states)");
  Scenario s;
  s.root = root;
  s.file = root.file();
  s.name = root.get<std::string>("name", std::filesystem::path(root.file()).stem().string());
  s.duration = positive(root, "duration", 1.0, false);
  if (s.duration > kMaxScenarioDuration)
    root.failAt("duration", "at most " + fmt(kMaxScenarioDuration) + " s, got " + fmt(s.duration));
  s.gravity = root.get<bool>("gravity", true);
  s.end_stops = root.get<bool>("end_stops", true);
  s.physics_substeps = root.get<int>("physics_substeps", 1);
  if (s.physics_substeps < 1 || s.physics_substeps > kMaxPhysicsSubsteps)
    root.failAt("physics_substeps", "an integer in [1, " + std::to_string(kMaxPhysicsSubsteps) + "], got " +
                                        std::to_string(s.physics_substeps));
  s.controller = controllerConfig(root, s.gravity, controller_overrides);
  for (const ConfigNode& o : root.sequence("scene", "scene object")) s.scene.push_back(parseObject(o));
  const TaskSequencer::Options options = scenarioSequencerOptions();
  {
    // Sorted by time through an index: assigning a YAML::Node (inside
    // ConfigNode) rewrites the tree it refers to, so events are only ever
    // copy-constructed, never assigned.
    std::vector<ScenarioEvent> events;
    for (const ConfigNode& e : root.sequence("timeline", "timeline event"))
      events.push_back(parseControllerEvent(e, false, options.custom_events));
    std::vector<std::size_t> order(events.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return events[a].at < events[b].at; });
    s.timeline.reserve(events.size());
    for (const std::size_t i : order) s.timeline.push_back(events[i]);
  }
  for (const ScenarioEvent& e : s.timeline)
    if (e.kind == ControllerEvent::Kind::Custom) trajectoryOf(e);
  if (root.has("states")) {
    s.states_node = root.child("states", "states");
    const TaskSequencer sequencer = TaskSequencer::fromConfig(s.states_node, options);
    s.states = sequencer.states();
    for (const SequencerState& st : s.states) {
      for (const ScenarioEvent& e : st.on_enter)
        if (e.kind == ControllerEvent::Kind::Custom) trajectoryOf(e);
      for (const SequencerTransition& tr : st.transitions)
        if (tr.kind == SequencerTransition::Kind::Custom)
          contactConditionOf(tr.node.child(tr.custom, tr.node.context() + ": " + tr.custom), "force_above");
    }
  }
  if (root.has("force_reference")) {
    s.force_reference_node = root.child("force_reference", "force_reference");
    if (s.force_reference_node.isMap()) s.force_settle = positive(s.force_reference_node, "settle", 0.0, true);
    s.force_reference = contactConditionOf(s.force_reference_node, "value");
    s.has_force_reference = true;
  }
  if (root.has("obstacle")) {
    s.obstacle_node = root.child("obstacle", "obstacle");
    const ContactCondition o = contactConditionOf(s.obstacle_node, "unused");
    s.has_obstacle = true;
    s.obstacle_frame = o.frame;
    s.obstacle_object = o.object;
  }
  if (root.has("ft_sensors")) {
    s.ft_sensors_node = root.child("ft_sensors", "ft_sensors");
    if (!s.ft_sensors_node.isSequence()) s.ft_sensors_node.fail("expected a list of fixed joint names");
    for (const YAML::Node& j : s.ft_sensors_node.yaml()) {
      if (!j.IsScalar()) s.ft_sensors_node.fail("expected a list of fixed joint names");
      s.ft_sensors.push_back(j.as<std::string>());
    }
  }
  if (root.has("wrench_estimation")) {
    const ConfigNode w = root.child("wrench_estimation", "wrench_estimation");
    if (!w.isMap())
      w.fail("expected a map {sensor, contact_frame, type, object, settle} or {contacts: [{frame, type, object}], settle}");
    s.wrench_estimation_node = w;
    s.has_wrench_estimation = true;
    s.estimation_settle = positive(w, "settle", 0.0, true);
    if (w.has("contacts")) {
      if (w.has("sensor") || w.has("contact_frame") || w.has("type") || w.has("object"))
        w.fail("give either 'contacts' (several contacts, every ft_sensors reading) or sensor/contact_frame/type/object, not both");
      for (const ConfigNode& c : w.sequence("contacts", "wrench_estimation: contact")) {
        if (!c.isMap()) c.fail("a contact must be a map {frame, type, object}");
        EstimationContactSpec spec;
        spec.node = c;
        spec.frame = c.get<std::string>("frame");
        spec.type = estimationContactType(c);
        spec.object = c.get<std::string>("object");
        for (const EstimationContactSpec& other : s.estimation_contacts)
          if (other.frame == spec.frame) c.failAt("frame", "contact frame '" + spec.frame + "' listed twice");
        c.checkNoUnknownKeys();
        s.estimation_contacts.push_back(spec);
      }
      if (s.estimation_contacts.empty()) w.failAt("contacts", "expected a non-empty list of contacts");
      if (s.ft_sensors.empty()) w.fail("the 'contacts' form estimates from the 'ft_sensors' readings; list them");
    } else {
      s.estimation_sensor = w.get<std::string>("sensor");
      s.estimation_frame = w.get<std::string>("contact_frame");
      s.estimation_type = estimationContactType(w);
      s.estimation_object = w.get<std::string>("object");
    }
    w.checkNoUnknownKeys();
  }
  for (const ConfigNode& a : root.sequence("arm_force_regulation", "arm force")) {
    if (!a.isMap()) a.fail("an arm force entry must be a map {frame, object, value, settle}");
    ArmForceSpec spec;
    spec.node = a;
    spec.frame = a.get<std::string>("frame");
    spec.object = a.get<std::string>("object");
    spec.value = positive(a, "value", 0.0, false);
    spec.settle = positive(a, "settle", 0.5, true);
    a.checkNoUnknownKeys();
    s.arm_forces.push_back(spec);
  }
  for (const ConfigNode& f : root.sequence("force_tasks", "force task")) {
    if (!f.isMap()) f.fail("a force task entry must be a map {task, frame, object, settle}");
    ForceTaskSpec spec;
    spec.node = f;
    spec.task = f.get<std::string>("task");
    spec.frame = f.get<std::string>("frame", "");
    spec.object = f.get<std::string>("object");
    spec.settle = positive(f, "settle", 0.3, true);
    spec.filter = positive(f, "filter", 0.005, true);
    if (f.has("states")) {
      const ConfigNode list = f.child("states");
      if (!list.isSequence()) f.failAt("states", "expected a list of state names");
      for (const YAML::Node& n : list.yaml()) spec.states.push_back(n.as<std::string>());
    }
    f.checkNoUnknownKeys();
    s.force_tasks.push_back(spec);
  }
  for (const ForceTaskSpec& f : s.force_tasks)
    for (const std::string& name : f.states)
      if (std::none_of(s.states.begin(), s.states.end(), [&](const SequencerState& x) { return x.name == name; }))
        f.node.failAt("states", "unknown state '" + name + "'");
  for (const ConfigNode& f : root.sequence("feet", "foot")) {
    if (!f.isMap()) f.fail("a foot must be a map {frame, size: [x, y], center: [x, y]}");
    FootSpec foot;
    foot.node = f;
    foot.frame = f.get<std::string>("frame");
    const VectorX size = f.vector("size", 2);
    if (!(size[0] > 0.0 && size[1] > 0.0)) f.failAt("size", "must be positive");
    foot.size_x = size[0], foot.size_y = size[1];
    const VectorX center = f.vector("center", 2, VectorX::Zero(2));
    foot.center_x = center[0], foot.center_y = center[1];
    f.checkNoUnknownKeys();
    s.feet.push_back(foot);
  }
  s.com_task = root.get<std::string>("com_task", "com");
  s.tracked_frame = root.get<std::string>("ee_frame", "");
  s.robot_colliders = parseRobotColliders(root);  // robot_collider.cpp
  s.pushes = parsePushSequence(root.child("pushes", "pushes"), s.duration);  // push_sequence.cpp
  root.checkNoUnknownKeys();
  return s;
} catch (const YAML::Exception& e) {
  throw ConfigNode::yamlError(root.file(), e);
}

Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides) {
  const ConfigNode root = ConfigNode::loadFile(path);
  for (const YamlOverride& o : overrides.scenario) applyOverride(root.yaml(), o, path);
  return parseScenario(root, overrides.controller);
}

}  // namespace hierarch::sandbox
