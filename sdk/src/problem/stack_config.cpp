#include "hierarch/problem/stack_config.hpp"

#include <algorithm>

#include "hierarch/config/closest_name.hpp"

namespace hierarch {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<std::string> levelEntries(const ConfigNode& config, const YAML::Node& level) {
  std::vector<std::string> names;
  if (level.IsScalar()) return {level.Scalar()};
  if (!level.IsSequence())
    config.failAt("levels", "expected a list of levels, each a list of task names: [[a, b], [c]]");
  for (const YAML::Node& n : level) {
    if (!n.IsScalar()) config.failAt("levels", "expected task names inside each level: [[a, b], [c]]");
    names.push_back(n.Scalar());
  }
  return names;
}

}  // namespace

Priorities readLevels(const ConfigNode& config, const std::vector<std::string>& task_names, bool& given) {
  Priorities priorities;
  given = config.has("levels");
  if (!given) {
    for (int i = 0; i < static_cast<int>(task_names.size()); ++i) priorities.levels.push_back({i});
    return priorities;
  }
  const YAML::Node levels = config.child("levels").yaml();
  if (!levels.IsSequence() || levels.size() == 0)
    config.failAt("levels", "expected a list of levels, each a list of task names: [[a, b], [c]]");
  std::vector<bool> placed(task_names.size(), false);
  for (const YAML::Node& level : levels) {
    std::vector<int> indices;
    for (const std::string& name : levelEntries(config, level)) {
      const auto it = std::find(task_names.begin(), task_names.end(), name);
      if (it == task_names.end())
        config.failAt("levels", "unknown task '" + name + "'" + closestNameSuffix(name, task_names) +
                                    "; known tasks: " + joined(task_names));
      const int index = static_cast<int>(it - task_names.begin());
      if (placed[index]) config.failAt("levels", "task '" + name + "' appears twice");
      placed[index] = true;
      indices.push_back(index);
    }
    if (indices.empty()) config.failAt("levels", "a level is empty");
    priorities.levels.push_back(indices);
  }
  for (std::size_t i = 0; i < placed.size(); ++i)
    if (!placed[i]) config.failAt("levels", "task '" + task_names[i] + "' is in no level");
  return priorities;
}

std::vector<std::vector<std::string>> levelNames(const Priorities& priorities,
                                                 const std::vector<std::string>& task_names) {
  std::vector<std::vector<std::string>> out;
  for (const auto& level : priorities.levels) {
    std::vector<std::string> names;
    for (const int t : level) names.push_back(task_names[t]);
    out.push_back(names);
  }
  return out;
}

std::vector<std::string> checkSolverNode(const ConfigNode& solver, const std::vector<std::string>& solver_types) {
  if (!solver.isMap()) solver.fail("expected a map: `solver: {type: NAME, NAME: {options}}`");
  std::vector<std::string> blocks;
  const std::string type = solver.get<std::string>("type");
  for (const auto& [key, value] : solver.entries()) {
    if (key == "type") continue;
    if (key == type && std::find(solver_types.begin(), solver_types.end(), key) == solver_types.end()) {
      blocks.push_back(key);  // the block of an unknown type: the type's error comes first
      continue;
    }
    if (std::find(solver_types.begin(), solver_types.end(), key) != solver_types.end()) {
      if (!value.isMap() && value.valid())
        solver.failAt(key, "expected a map of the '" + key + "' solver's options");
      blocks.push_back(key);
      continue;
    }
    if (key == "levels")
      solver.failAt(key,
                    "the hierarchy is named once for every solver, at the top level of the file: move "
                    "`levels: [...]` out of `solver:` to sit beside `tasks:` (docs/config.md, \"Levels\")");
    const std::string near = closestName(key, solver_types);
    if (!near.empty())
      solver.failAt(key, "unknown solver block '" + key + "' (did you mean '" + near + "'?); known solvers: " +
                             joined(solver_types));
    solver.failAt(key,
                  "solver options go into a block named after the solver, e.g. `solver: {type: " + type +
                      ", " + type + ": {" + key + ": ...}}`, so that the file runs under every solver (docs/config.md); "
                      "known solvers: " + joined(solver_types));
  }
  return blocks;
}

ConfigNode solverOptions(const ConfigNode& solver, const std::string& type) {
  if (solver.has(type)) {
    const ConfigNode block = solver.child(type, "solver: " + type);
    if (block.valid()) return block;
  }
  return ConfigNode(YAML::Node(YAML::NodeType::Map), solver.file(), "solver: " + type);
}

}  // namespace hierarch
