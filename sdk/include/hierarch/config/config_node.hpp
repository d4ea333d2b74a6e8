#pragma once
// A YAML node that knows where it comes from (file, line, the item it
// configures) and which of its keys were read, so that every error names the
// file, the line and the key, and unknown keys are reported instead of
// silently ignored.
//
// Copying or assigning a ConfigNode rebinds it to the other node: the YAML node
// is held through a shared pointer and never assigned (yaml-cpp's
// YAML::Node::operator= writes through into the document the left-hand side
// refers to).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "hierarch/config/config_error.hpp"

namespace hierarch {

class ConfigNode {
 public:
  ConfigNode();
  /// `context` names what the node configures, e.g. "task 'left_hand'".
  ConfigNode(YAML::Node node, std::string file, std::string context);

  /// Parses a YAML file; throws ConfigError with the file and line of a syntax error.
  static ConfigNode loadFile(const std::string& path);
  static ConfigNode loadString(const std::string& yaml, const std::string& name = "<string>");
  /// A yaml-cpp exception raised while reading a document of `file` (by code
  /// that walks yaml() itself) as a ConfigError at the file and line it marks.
  static ConfigError yamlError(const std::string& file, const YAML::Exception& e);

  bool valid() const { return node_->IsDefined() && !node_->IsNull(); }
  bool isMap() const { return node_->IsMap(); }
  bool isSequence() const { return node_->IsSequence(); }
  bool isScalar() const { return node_->IsScalar(); }
  bool has(const std::string& key) const;

  /// Required value; throws if missing or of the wrong type.
  template <typename T>
  T get(const std::string& key) const;
  /// Optional value with a default.
  template <typename T>
  T get(const std::string& key, const T& fallback) const;
  /// An optional integer that must lie in [min, max] (a size, a count, a
  /// number of iterations): "key 'facets': must be between 3 and 64, got 1000".
  int boundedInt(const std::string& key, int fallback, int min, int max) const;

  /// A vector from a sequence, or from a scalar broadcast to `size` entries.
  /// size < 0: any length (a scalar is then a vector of one).
  Eigen::VectorXd vector(const std::string& key, int size) const;
  Eigen::VectorXd vector(const std::string& key, int size, const Eigen::VectorXd& fallback) const;

  /// Sub-node (marks the key as used). Missing keys give an invalid node.
  ConfigNode child(const std::string& key, const std::string& context = "") const;
  /// Elements of a sequence under key (empty if the key is absent).
  std::vector<ConfigNode> sequence(const std::string& key, const std::string& element_context) const;
  /// The (key, value) pairs of a map node, keys in file order.
  std::vector<std::pair<std::string, ConfigNode>> entries() const;

  /// The same node (sharing its record of read keys) under another context.
  ConfigNode withContext(const std::string& context) const {
    ConfigNode copy = *this;
    copy.context_ = context;
    return copy;
  }

  /// Throws for the first key that no get/child/has call asked for.
  void checkNoUnknownKeys() const;

  /// Throws "file:line: context: what" at this node, or at one of its keys.
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void failAt(const std::string& key, const std::string& what) const;

  int line() const;  ///< 1-based; 0 when unknown.
  const std::string& file() const { return file_; }
  const std::string& context() const { return context_; }
  /// Directory of the file, to resolve relative paths ("." for strings).
  std::string directory() const;
  const YAML::Node& yaml() const { return *node_; }

 private:
  std::string where(const YAML::Node& at) const;
  YAML::Node lookup(const std::string& key) const;
  template <typename T>
  T convert(const YAML::Node& value, const std::string& key) const;

  /// A key of a map as text; a list or map used as a key is a ConfigError.
  std::string keyText(const YAML::Node& key) const;

  std::shared_ptr<const YAML::Node> node_;
  std::string file_ = "<config>";
  std::string context_;
  std::shared_ptr<std::set<std::string>> used_ = std::make_shared<std::set<std::string>>();
};

}  // namespace hierarch
