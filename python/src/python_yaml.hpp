#pragma once
// Python values <-> YAML, so that a controller can be built from a dict (as
// from the file it mirrors) and a YAML file read into a dict:
//   dict -> map, list / tuple / numpy array -> sequence, bool -> true/false,
//   int / float -> number (shortest round-trip text), str -> string, None -> null.
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "hierarch/config/config_node.hpp"

namespace hierarch::python {

namespace py = pybind11;

/// The YAML text of a Python value (TypeError naming the path of a value
/// that has no YAML form, e.g. "tasks[2].kp: cannot be written as YAML (a set)").
std::string toYamlText(py::handle value);
/// A Python value as a configuration node named `source` (file of its
/// messages; relative paths resolve against its directory). The node is the
/// parsed text of toYamlText, so its messages carry lines of that text.
ConfigNode toConfigNode(py::handle value, const std::string& source);
/// A YAML node as Python values (plain scalars become int, float, bool or None
/// when they read as one, quoted scalars stay strings).
py::object fromYaml(const YAML::Node& node);

}  // namespace hierarch::python
