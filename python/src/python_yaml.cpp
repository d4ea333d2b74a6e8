#include "python_yaml.hpp"

#include <cmath>
#include <regex>

#include "bindings.hpp"

namespace hierarch::python {
namespace {

std::string numberText(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  return py::repr(py::float_(x)).cast<std::string>();
}

YAML::Node toYaml(py::handle value, const std::string& path) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
  if (py::isinstance<py::float_>(value)) return YAML::Node(numberText(value.cast<double>()));
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype"))  // a numpy array or scalar
    return toYaml(value.attr("tolist")(), path);
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& item : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(item.first))
        throw py::type_error(path + ": keys must be strings, got " + py::repr(item.first).cast<std::string>());
      const std::string key = item.first.cast<std::string>();
      map[key] = toYaml(item.second, path.empty() ? key : path + "." + key);
    }
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    int k = 0;
    for (const py::handle item : value) seq.push_back(toYaml(item, path + "[" + std::to_string(k++) + "]"));
    return seq;
  }
  throw py::type_error((path.empty() ? std::string("value") : path) + ": cannot be written as YAML (" +
                       py::str(value.get_type().attr("__name__")).cast<std::string>() + ")");
}

py::object scalarFromYaml(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return py::str(text);  // quoted: a string
  static const std::regex integer("[-+]?[0-9]+");
  static const std::regex real("[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?|[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN)");
  if (text == "true" || text == "True" || text == "TRUE") return py::bool_(true);
  if (text == "false" || text == "False" || text == "FALSE") return py::bool_(false);
  if (text == "~" || text == "null" || text == "Null" || text == "NULL") return py::none();
  if (std::regex_match(text, integer)) return py::int_(py::str(text));
  if (std::regex_match(text, real)) return py::float_(node.as<double>());
  return py::str(text);
}

}  // namespace

std::string toYamlText(py::handle value) {
  YAML::Emitter out;
  out << toYaml(value, "");
  return out.c_str();
}

ConfigNode toConfigNode(py::handle value, const std::string& source) {
  return ConfigNode::loadString(toYamlText(value), source);
}

py::object fromYaml(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return py::none();
  if (node.IsScalar()) return scalarFromYaml(node);
  if (node.IsSequence()) {
    py::list list;
    for (const YAML::Node& item : node) list.append(fromYaml(item));
    return std::move(list);
  }
  py::dict dict;
  for (const auto& kv : node) dict[fromYaml(kv.first)] = fromYaml(kv.second);
  return std::move(dict);
}

void bindYaml(py::module_& m) {
  m.def(
      "load_yaml", [](const std::string& path) { return fromYaml(ConfigNode::loadFile(path).yaml()); }, py::arg("path"),
      "A YAML file (a controller configuration, a scenario) as Python values; raises ConfigError (file:line)");
  m.def("to_yaml", &toYamlText, py::arg("value"),
        "The YAML text a dict becomes (Controller.from_dict's messages give lines of this text)");
}

}  // namespace hierarch::python
