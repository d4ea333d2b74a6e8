#include "hierarch/sandbox/yaml_overrides.hpp"

#include <algorithm>
#include <cctype>

#include "hierarch/config/closest_name.hpp"

namespace hierarch::sandbox {
namespace {

const char* const kScenarioPrefix = "scenario.";
const char* const kControllerPrefix = "controller.";

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

[[noreturn]] void fail(const YamlOverride& o, const std::string& what) {
  throw OverrideError((o.origin.empty() ? std::string() : o.origin + ": ") + "override '" + o.path + "': " + what);
}

std::string kindOf(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Scalar: return "the value '" + node.Scalar() + "'";
    default: return "empty";
  }
}

/// A deep copy built node by node, so that it carries no line marks of the
/// file it was read from (errors on it must not point into that file).
YAML::Node unmarkedCopy(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return YAML::Node(node.Scalar());
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const YAML::Node& e : node) out.push_back(unmarkedCopy(e));
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& kv : node) out[kv.first.Scalar()] = unmarkedCopy(kv.second);
      return out;
    }
    default: return YAML::Node(YAML::NodeType::Null);
  }
}

std::vector<std::string> keysOf(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map)
    if (kv.first.IsScalar()) keys.push_back(kv.first.Scalar());
  return keys;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::string yamlNodeLocation(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? file + ":" + std::to_string(mark.line + 1) : file;
}

std::vector<std::string> overridePathSegments(const std::string& path) {
  const std::string rest = startsWith(path, kScenarioPrefix)     ? path.substr(std::string(kScenarioPrefix).size())
                           : startsWith(path, kControllerPrefix) ? path.substr(std::string(kControllerPrefix).size())
                                                                 : path;
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = rest.find('.', start);
    segments.push_back(rest.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return segments;
}

void addOverride(ScenarioOverrides& overrides, const std::string& path, const YAML::Node& value,
                 const std::string& origin) {
  const YamlOverride o{path, value, origin};
  const bool scenario = startsWith(path, kScenarioPrefix), controller = startsWith(path, kControllerPrefix);
  if (!scenario && !controller)
    fail(o, "a path starts with 'scenario.' (the scenario YAML) or 'controller.' (its controller YAML)");
  for (const std::string& segment : overridePathSegments(path))
    if (segment.empty()) fail(o, "empty segment (segments are keys or list indices separated by single '.')");
  if (!value.IsDefined()) fail(o, "no value");
  (scenario ? overrides.scenario : overrides.controller).push_back(o);
}

YamlOverride parseOverrideAssignment(const std::string& text, const std::string& origin) {
  const std::size_t eq = text.find('=');
  YamlOverride o{eq == std::string::npos ? text : text.substr(0, eq), YAML::Node(), origin};
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw OverrideError(origin + ": expected PATH=VALUE (e.g. scenario.duration=0.5), got '" + text + "'");
  try {
    o.value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail(o, "the value '" + text.substr(eq + 1) + "' is not YAML: " + e.msg);
  }
  return o;
}

void applyOverride(YAML::Node root, const YamlOverride& o, const std::string& file) {
  const std::vector<std::string> segments = overridePathSegments(o.path);
  const std::string document = startsWith(o.path, kScenarioPrefix) ? "scenario" : "controller";
  // The nodes along the path. Copy-constructed only: assigning a YAML::Node
  // writes through into the tree it refers to (config_node.hpp).
  std::vector<YAML::Node> chain{root};
  std::string walked = document;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& segment = segments[i];
    const YAML::Node& node = chain.back();
    const bool last = i + 1 == segments.size();
    if (node.IsMap()) {
      const YAML::Node child = node[segment];  // const: does not insert
      if (!child.IsDefined()) {
        if (!last) {
          const std::vector<std::string> keys = keysOf(node);
          fail(o, "no key '" + segment + "' in '" + walked + "' (" + yamlNodeLocation(file, node) + ")" +
                      closestNameSuffix(segment, keys) + "; its keys: " + (keys.empty() ? "none" : joined(keys)) +
                      " (only the last segment may be a new key)");
        }
      } else if (last && child.IsMap() && !o.value.IsMap()) {
        fail(o, "'" + walked + "." + segment + "' (" + yamlNodeLocation(file, child) + ") is a map (keys " +
                    joined(keysOf(child)) +
                    "); give the path of one of its values, or a map");
      }
      if (last) {
        YAML::Node parent = node;
        parent[segment] = unmarkedCopy(o.value);
        return;
      }
      chain.push_back(child);
    } else if (node.IsSequence()) {
      const bool digits = !segment.empty() && segment.size() < 10 &&
                          std::all_of(segment.begin(), segment.end(), [](unsigned char c) { return std::isdigit(c); });
      if (!digits)
        fail(o, "'" + walked + "' (" + yamlNodeLocation(file, node) + ") is " + kindOf(node) + ": '" + segment +
                    "' is not a list index (0, 1, ...)");
      const std::size_t index = std::stoul(segment);
      if (index >= node.size())
        fail(o, "index " + segment + " is out of range: '" + walked + "' (" + yamlNodeLocation(file, node) +
                    ") is " + kindOf(node));
      if (last) {
        YAML::Node parent = node;
        parent[index] = unmarkedCopy(o.value);
        return;
      }
      chain.push_back(node[index]);
    } else {
      fail(o, "'" + walked + "' (" + yamlNodeLocation(file, node) + ") is " + kindOf(node) + ", it has no '" +
                  segment + "'");
    }
    walked += "." + segment;
  }
}

std::string overrideValueText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << value;
  return out.c_str();
}

}  // namespace hierarch::sandbox
