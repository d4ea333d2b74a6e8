#pragma once
// Overrides of a scenario and of its controller by path (`hierarch sandbox run
// --set`, `hierarch sandbox sweep`, docs/sandbox.md "Sweeps"): a value replaces
// the node at `scenario.<path>` in the scenario YAML or `controller.<path>` in
// the controller YAML it refers to, on the parsed tree, before the scenario
// and the controller are built (no edited copy is written, so relative paths
// such as the URDF's still resolve from the original files).
//
// A path is keys and list indices separated by '.', e.g.
// `controller.levels.0.tasks.1.weight`, `scenario.duration`. Every segment must
// exist, except the last one of a map, which may be a new key. An override
// that does not fit the tree is an OverrideError naming the override's origin
// (e.g. "sweep.yaml:12"), the path and what is there instead.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "hierarch/config/config_error.hpp"

namespace hierarch::sandbox {

/// An override path that does not fit the YAML it overrides.
class OverrideError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

struct YamlOverride {
  std::string path;    ///< The full path, "scenario.duration" or "controller.solver.type".
  YAML::Node value;    ///< The new value (a scalar, a list or a map).
  std::string origin;  ///< Where the override was given: "sweep.yaml:12", "--set".
};

/// The overrides of one run, in the order they are applied.
struct ScenarioOverrides {
  std::vector<YamlOverride> scenario;    ///< `scenario.*`, applied to the scenario YAML
  std::vector<YamlOverride> controller;  ///< `controller.*`, applied to its controller YAML
  bool empty() const { return scenario.empty() && controller.empty(); }
};

/// Files `path` (which must start with "scenario." or "controller.") under its
/// document; throws OverrideError "origin: override 'path': ..." otherwise.
void addOverride(ScenarioOverrides& overrides, const std::string& path, const YAML::Node& value,
                 const std::string& origin);

/// Parses "PATH=VALUE" (VALUE in YAML: 0.5, hqp, [1, 2, 3], {a: 1}) into an override.
YamlOverride parseOverrideAssignment(const std::string& text, const std::string& origin);

/// The path's segments after its document prefix ("scenario." / "controller.").
std::vector<std::string> overridePathSegments(const std::string& path);

/// Replaces the node at the override's path in `root` (a document of `file`)
/// by a copy of its value (without the source's line marks). Throws
/// OverrideError when a segment is missing (but the last one of a map), a
/// list index is not a number or out of range, or the path goes through a scalar.
void applyOverride(YAML::Node root, const YamlOverride& override_, const std::string& file);

/// "file:line" of a node of a document of `file` ("file" when it has no mark).
std::string yamlNodeLocation(const std::string& file, const YAML::Node& node);

/// The value as one line of YAML (flow style), for tables and command lines.
std::string overrideValueText(const YAML::Node& value);

}  // namespace hierarch::sandbox
