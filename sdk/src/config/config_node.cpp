#include "hierarch/config/config_node.hpp"

#include <filesystem>

#include "hierarch/config/closest_name.hpp"

namespace hierarch {

namespace {

/// What a node is, for "expected X, got Y".
std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  const std::string& text = node.Scalar();
  return "'" + (text.size() <= 40 ? text : text.substr(0, 37) + "...") + "'";
}

}  // namespace

ConfigNode::ConfigNode() : node_(std::make_shared<const YAML::Node>()) {}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string context)
    : node_(std::make_shared<const YAML::Node>(std::move(node))), file_(std::move(file)), context_(std::move(context)) {}

ConfigNode ConfigNode::loadFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path + ": is a directory, not a YAML file");
  try {
    return ConfigNode(YAML::LoadFile(path), path, "");
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

ConfigNode ConfigNode::loadString(const std::string& yaml, const std::string& name) {
  try {
    return ConfigNode(YAML::Load(yaml), name, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

ConfigError ConfigNode::yamlError(const std::string& file, const YAML::Exception& e) {
  const std::string line = e.mark.line >= 0 ? ":" + std::to_string(e.mark.line + 1) : "";
  const bool conversion = dynamic_cast<const YAML::BadConversion*>(&e) != nullptr;
  return ConfigError(file + line + ": " +
                     (conversion ? "a value of the wrong kind (e.g. a list or map where a name or number belongs)"
                                 : "invalid YAML structure") +
                     " (yaml-cpp: " + e.msg + ")");
}

int ConfigNode::line() const {
  const YAML::Mark mark = node_->Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string ConfigNode::directory() const {
  if (file_.empty() || file_[0] == '<') return ".";
  const std::filesystem::path parent = std::filesystem::path(file_).parent_path();
  return parent.empty() ? "." : parent.string();
}

std::string ConfigNode::where(const YAML::Node& at) const {
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : node_->Mark();
  std::string out = file_;
  if (mark.line >= 0) out += ":" + std::to_string(mark.line + 1);
  out += ": ";
  if (!context_.empty()) out += context_ + ": ";
  return out;
}

void ConfigNode::fail(const std::string& what) const { throw ConfigError(where(*node_) + what); }

void ConfigNode::failAt(const std::string& key, const std::string& what) const {
  throw ConfigError(where(lookup(key)) + "key '" + key + "': " + what);
}

std::string ConfigNode::keyText(const YAML::Node& key) const {
  if (key.IsScalar()) return key.Scalar();
  throw ConfigError(where(key) + "expected a key name, got " + describe(key) + " as a key");
}

YAML::Node ConfigNode::lookup(const std::string& key) const {
  if (!node_->IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (const auto& kv : *node_)
    if (keyText(kv.first) == key) return kv.second;
  return YAML::Node(YAML::NodeType::Undefined);
}

bool ConfigNode::has(const std::string& key) const {
  used_->insert(key);
  const YAML::Node value = lookup(key);
  return value.IsDefined() && !value.IsNull();
}

namespace {

template <typename T>
const char* typeName() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  if constexpr (std::is_integral_v<T>) return "an integer";
  if constexpr (std::is_floating_point_v<T>) return "a number";
  return "a string";
}

}  // namespace

template <typename T>
T ConfigNode::convert(const YAML::Node& value, const std::string& key) const {
  if (!value.IsScalar())
    throw ConfigError(where(value) + "key '" + key + "': expected " + typeName<T>() + ", got " + describe(value));
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where(value) + "key '" + key + "': expected " + typeName<T>() + ", got " + describe(value));
  }
}

template <typename T>
T ConfigNode::get(const std::string& key) const {
  used_->insert(key);
  const YAML::Node value = lookup(key);
  if (!value.IsDefined() || value.IsNull()) fail("missing required key '" + key + "'");
  return convert<T>(value, key);
}

template <typename T>
T ConfigNode::get(const std::string& key, const T& fallback) const {
  used_->insert(key);
  const YAML::Node value = lookup(key);
  if (!value.IsDefined() || value.IsNull()) return fallback;
  return convert<T>(value, key);
}

int ConfigNode::boundedInt(const std::string& key, int fallback, int min, int max) const {
  const int n = get<int>(key, fallback);
  if (n < min || n > max)
    failAt(key, "must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " + std::to_string(n));
  return n;
}

template double ConfigNode::get<double>(const std::string&) const;
template int ConfigNode::get<int>(const std::string&) const;
template bool ConfigNode::get<bool>(const std::string&) const;
template std::string ConfigNode::get<std::string>(const std::string&) const;
template double ConfigNode::get<double>(const std::string&, const double&) const;
template int ConfigNode::get<int>(const std::string&, const int&) const;
template bool ConfigNode::get<bool>(const std::string&, const bool&) const;
template std::string ConfigNode::get<std::string>(const std::string&, const std::string&) const;

Eigen::VectorXd ConfigNode::vector(const std::string& key, int size) const {
  used_->insert(key);
  const YAML::Node value = lookup(key);
  if (!value.IsDefined() || value.IsNull()) fail("missing required key '" + key + "'");
  if (value.IsScalar()) {
    const double x = convert<double>(value, key);
    return Eigen::VectorXd::Constant(size < 0 ? 1 : size, x);
  }
  if (!value.IsSequence())
    throw ConfigError(where(value) + "key '" + key + "': expected a list of numbers, got " + describe(value));
  if (size >= 0 && static_cast<int>(value.size()) != size)
    throw ConfigError(where(value) + "key '" + key + "': expected " + std::to_string(size) + " numbers, got " +
                      std::to_string(value.size()));
  Eigen::VectorXd out(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) out[static_cast<Eigen::Index>(i)] = convert<double>(value[i], key);
  return out;
}

Eigen::VectorXd ConfigNode::vector(const std::string& key, int size, const Eigen::VectorXd& fallback) const {
  if (!has(key)) return fallback;
  return vector(key, size);
}

ConfigNode ConfigNode::child(const std::string& key, const std::string& context) const {
  used_->insert(key);
  return ConfigNode(lookup(key), file_, context.empty() ? context_ : context);
}

std::vector<ConfigNode> ConfigNode::sequence(const std::string& key, const std::string& element_context) const {
  used_->insert(key);
  const YAML::Node value = lookup(key);
  std::vector<ConfigNode> out;
  if (!value.IsDefined() || value.IsNull()) return out;
  if (!value.IsSequence()) throw ConfigError(where(value) + "key '" + key + "': expected a list, got " + describe(value));
  for (std::size_t i = 0; i < value.size(); ++i)
    out.emplace_back(value[i], file_, element_context + " #" + std::to_string(i + 1));
  return out;
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  std::vector<std::pair<std::string, ConfigNode>> out;
  if (!node_->IsMap()) return out;
  for (const auto& kv : *node_) {
    const std::string key = keyText(kv.first);
    used_->insert(key);
    out.emplace_back(key, ConfigNode(kv.second, file_, context_));
  }
  return out;
}

void ConfigNode::checkNoUnknownKeys() const {
  if (!node_->IsMap()) return;
  const std::vector<std::string> known(used_->begin(), used_->end());
  for (const auto& kv : *node_) {
    const std::string key = keyText(kv.first);
    if (used_->count(key) == 0)
      throw ConfigError(where(kv.first) + "unknown key '" + key + "'" + closestNameSuffix(key, known));
  }
}

}  // namespace hierarch
