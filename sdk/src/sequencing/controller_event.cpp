#include "hierarch/sequencing/controller_event.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "hierarch/config/closest_name.hpp"

namespace hierarch {
namespace {

const char* const kKinds[] = {"set_target", "weight", "transition", "hierarchy", "insert", "delete", "enable", "disable"};

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

double nonNegative(const ConfigNode& node, const std::string& key, double fallback) {
  const double x = node.get<double>(key, fallback);
  if (!(x >= 0.0) || !std::isfinite(x)) node.failAt(key, "must be finite and >= 0, got " + fmt(x));
  return x;
}

Levels readEventLevels(const ConfigNode& body) {
  const ConfigNode levels = body.child("levels");
  if (!levels.valid() || !levels.isSequence() || levels.yaml().size() == 0)
    body.failAt("levels", "expected a list of levels, e.g. [[a], [b, c]]");
  Levels out;
  for (const YAML::Node& level : levels.yaml()) {
    std::vector<std::string> names;
    if (level.IsScalar()) names.push_back(level.Scalar());
    else if (level.IsSequence())
      for (const YAML::Node& n : level) {
        if (!n.IsScalar()) body.failAt("levels", "expected task names");
        names.push_back(n.Scalar());
      }
    else body.failAt("levels", "expected task names");
    if (names.empty()) body.failAt("levels", "a level is empty");
    out.push_back(names);
  }
  return out;
}

void parseBody(ControllerEvent& e, const std::string& kind) {
  const ConfigNode& body = e.body;
  if (kind == "set_target") {
    e.kind = ControllerEvent::Kind::SetTarget;
    e.task = body.get<std::string>("task");
    e.value = body.vector("value", -1);
    e.duration = nonNegative(body, "duration", 0.0);
  } else if (kind == "weight") {
    e.kind = ControllerEvent::Kind::Weight;
    e.task = body.get<std::string>("task");
    e.number = nonNegative(body, "value", 0.0);
    e.duration = nonNegative(body, "duration", 0.0);
  } else if (kind == "transition") {
    e.kind = ControllerEvent::Kind::Transition;
    e.task = body.get<std::string>("task_i");
    e.task_j = body.get<std::string>("task_j");
    e.number = body.get<double>("to");
    if (!(e.number >= 0.0 && e.number <= 1.0)) body.failAt("to", "alpha must be in [0, 1], got " + fmt(e.number));
    e.duration = nonNegative(body, "duration", 1.0);
  } else if (kind == "hierarchy") {
    e.kind = ControllerEvent::Kind::Hierarchy;
    e.levels = readEventLevels(body);
    e.duration = nonNegative(body, "duration", 1.0);
    e.name = body.get<std::string>("name", "");
    const ConfigNode weights = body.child("weights");
    if (weights.valid()) {
      if (!weights.isMap()) body.failAt("weights", "expected a map {task: weight}");
      for (const auto& [task, w] : weights.entries()) {
        double value = -1.0;
        if (w.isScalar()) {
          try {
            value = w.yaml().as<double>();
          } catch (const YAML::Exception&) {
            w.fail("weights: '" + task + "': expected a number");
          }
        }
        if (!(value >= 0.0) || !std::isfinite(value)) w.fail("weights: '" + task + "': must be a finite number >= 0");
        e.weights[task] = value;
      }
    }
  } else if (kind == "enable" || kind == "disable") {
    e.kind = kind == "enable" ? ControllerEvent::Kind::Enable : ControllerEvent::Kind::Disable;
    e.constraint = body.get<std::string>("constraint");
  } else {  // insert / delete
    e.kind = kind == "insert" ? ControllerEvent::Kind::Insert : ControllerEvent::Kind::Delete;
    e.task = body.get<std::string>("task");
    e.duration = nonNegative(body, "duration", 1.0);
    if (body.has("level"))
      body.failAt("level", "a deleted task comes back at its own level (the hierarchy in force); "
                           "rearrange with a `hierarchy` event");
  }
}

std::string taskList(Controller& c) {
  std::string s;
  for (int i = 0; i < c.numTasks(); ++i) s += (s.empty() ? "" : ", ") + c.task(i).name();
  return s;
}

}  // namespace

const char* eventKindName(const ControllerEvent& e) {
  if (e.kind == ControllerEvent::Kind::Custom) return e.custom.c_str();
  return kKinds[static_cast<int>(e.kind)];
}

ControllerEvent parseControllerEvent(const ConfigNode& entry, bool relative, const std::vector<std::string>& custom_kinds) {
  if (!entry.isMap()) entry.fail("an event must be a map: {at: t, <kind>: {...}}");
  ControllerEvent e;
  e.node = entry;
  e.at = relative ? entry.get<double>("at", 0.0) : entry.get<double>("at");
  if (!(e.at >= 0.0) || !std::isfinite(e.at)) entry.failAt("at", "must be finite and >= 0");
  std::vector<std::string> kinds;
  for (const char* k : kKinds)
    if (entry.has(k)) kinds.push_back(k);
  for (const std::string& k : custom_kinds)
    if (entry.has(k)) kinds.push_back(k);
  if (kinds.size() != 1) {
    std::string known;
    for (const char* k : kKinds) known += (known.empty() ? "" : ", ") + std::string(k);
    for (const std::string& k : custom_kinds) known += ", " + k;
    entry.checkNoUnknownKeys();
    entry.fail(kinds.empty() ? "no event: expected one of " + known
                             : "more than one event in one entry ('" + kinds[0] + "', '" + kinds[1] + "')");
  }
  const std::string kind = kinds[0];
  e.body = entry.child(kind, kind);
  if (!e.body.isMap()) entry.failAt(kind, "expected a map");
  if (std::find(custom_kinds.begin(), custom_kinds.end(), kind) != custom_kinds.end()) {
    e.kind = ControllerEvent::Kind::Custom;
    e.custom = kind;
    entry.checkNoUnknownKeys();
    return e;  // the application reads (and checks) the body
  }
  parseBody(e, kind);
  e.body.checkNoUnknownKeys();
  entry.checkNoUnknownKeys();
  return e;
}

void checkControllerEvent(const ControllerEvent& e, Controller& c) {
  const ConfigNode& body = e.body;
  auto check_task = [&](const std::string& key, const std::string& task) {
    if (c.taskIndex(task) < 0) {
      std::vector<std::string> names;
      for (int i = 0; i < c.numTasks(); ++i) names.push_back(c.task(i).name());
      body.failAt(key, "unknown task '" + task + "'" + closestNameSuffix(task, names) + "; known tasks: " + taskList(c));
    }
  };
  switch (e.kind) {
    case ControllerEvent::Kind::SetTarget: {
      check_task("task", e.task);
      const int size = c.task(e.task).targetSize();
      if (size != e.value.size())
        body.failAt("value", "task '" + e.task + "' takes " + std::to_string(size) + " numbers, got " +
                                 std::to_string(e.value.size()));
      break;
    }
    case ControllerEvent::Kind::Weight:
    case ControllerEvent::Kind::Insert:
    case ControllerEvent::Kind::Delete: check_task("task", e.task); break;
    case ControllerEvent::Kind::Transition:
      check_task("task_i", e.task);
      check_task("task_j", e.task_j);
      break;
    case ControllerEvent::Kind::Hierarchy: {
      std::vector<std::string> seen;
      for (const auto& level : e.levels)
        for (const std::string& t : level) {
          check_task("levels", t);
          if (std::find(seen.begin(), seen.end(), t) != seen.end()) body.failAt("levels", "task '" + t + "' appears twice");
          seen.push_back(t);
        }
      for (int i = 0; i < c.numTasks(); ++i)
        if (std::find(seen.begin(), seen.end(), c.task(i).name()) == seen.end())
          body.failAt("levels", "task '" + c.task(i).name() + "' is in no level");
      for (const auto& w : e.weights) check_task("weights", w.first);
      break;
    }
    case ControllerEvent::Kind::Enable:
    case ControllerEvent::Kind::Disable: {
      Constraint* k = nullptr;
      try {
        k = &c.constraint(e.constraint);
      } catch (const ConfigError& err) {
        body.failAt("constraint", err.what());
      }
      if (std::strcmp(k->type(), "contact") != 0)
        body.failAt("constraint", "constraint '" + e.constraint + "' (type '" + k->type() +
                                      "') cannot be enabled or disabled at run time; only 'contact' constraints can");
      break;
    }
    case ControllerEvent::Kind::Custom: break;
  }
}

std::string applyControllerEvent(const ControllerEvent& e, Controller& c, double t) {
  const std::string over = e.duration > 0.0 ? " over " + fmt(e.duration) + " s" : std::string();
  switch (e.kind) {
    case ControllerEvent::Kind::SetTarget: {
      c.rampTarget(e.task, e.value, t, e.duration);
      if (auto* m = dynamic_cast<MotionTask*>(&c.task(e.task))) {  // a new set-point: no feed-forward
        const VectorX zero = VectorX::Zero(m->fullDimension());
        m->setReferenceVelocity(zero);
        m->setReferenceAcceleration(zero);
      }
      return "set_target " + e.task + over;
    }
    case ControllerEvent::Kind::Weight:
      c.rampWeight(e.task, e.number, t, e.duration);
      return "weight " + e.task + " -> " + fmt(e.number) + over;
    case ControllerEvent::Kind::Transition: {
      const bool ok = c.setPriority(e.task, e.task_j, e.number, t, e.duration);
      return "transition alpha(" + e.task + "," + e.task_j + ") -> " + fmt(e.number) + " over " + fmt(e.duration) + " s" +
             (ok ? "" : " [ignored: solver '" + std::string(c.solver().type()) + "' has no alphas]");
    }
    case ControllerEvent::Kind::Hierarchy: {
      for (const auto& [task, w] : e.weights) c.rampWeight(task, w, t, e.duration);
      c.setHierarchy(e.levels, t, e.duration);
      std::string h;
      for (std::size_t l = 0; l < e.levels.size(); ++l) {
        if (l > 0) h += "\u25B7";
        for (std::size_t k = 0; k < e.levels[l].size(); ++k) h += (k > 0 ? "," : "") + e.levels[l][k];
      }
      return "hierarchy " + (e.name.empty() ? std::string() : e.name + ": ") + h + " over " + fmt(e.duration) + " s";
    }
    case ControllerEvent::Kind::Insert:
      c.insertTask(e.task, t, e.duration);
      return "insert " + e.task + over;
    case ControllerEvent::Kind::Delete:
      c.deleteTask(e.task, t, e.duration);
      return "delete " + e.task + over;
    case ControllerEvent::Kind::Enable:
    case ControllerEvent::Kind::Disable: {
      const bool on = e.kind == ControllerEvent::Kind::Enable;
      c.setConstraintEnabled(e.constraint, on);
      return std::string(on ? "enable " : "disable ") + e.constraint;
    }
    case ControllerEvent::Kind::Custom: return e.custom;
  }
  return "";
}

}  // namespace hierarch
