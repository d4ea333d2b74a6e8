// ConfigNode: copies and assignment rebind (never write into the document),
// every yaml-cpp conversion problem becomes a ConfigError naming file, line,
// item and key, bounded integers, and a directory given as a file.
#include <gtest/gtest.h>

#include "support/config_error_message.hpp"
#include <unistd.h>

#include <filesystem>
#include <string>

#include "hierarch/config/config_node.hpp"

namespace hierarch {
namespace {

using test::configError;

const char* const kTwoItems =
    "first:\n"
    "  gain: 1\n"
    "second:\n"
    "  gain: 2\n";

TEST(ConfigNodeAssignment, CopyAssignmentRebindsAndLeavesTheDocumentAlone) {
  const ConfigNode root = ConfigNode::loadString(kTwoItems, "items.yaml");
  ConfigNode a = root.child("first", "item 'first'");
  const ConfigNode b = root.child("second", "item 'second'");
  a = b;  // yaml-cpp's Node::operator= would overwrite `first` in the document with `second`
  EXPECT_EQ(a.get<int>("gain"), 2);
  EXPECT_EQ(a.context(), "item 'second'");
  EXPECT_EQ(root.child("first").get<int>("gain"), 1);
  EXPECT_EQ(root.child("second").get<int>("gain"), 2);
  EXPECT_EQ(root.yaml()["first"]["gain"].as<int>(), 1);
}

TEST(ConfigNodeAssignment, MoveAssignmentAndCopiesRebindToo) {
  const ConfigNode root = ConfigNode::loadString(kTwoItems, "items.yaml");
  ConfigNode a = root.child("first");
  a = root.child("second");  // from a temporary
  EXPECT_EQ(a.get<int>("gain"), 2);
  ConfigNode c(a);
  c = root.child("first");
  EXPECT_EQ(c.get<int>("gain"), 1);
  EXPECT_EQ(a.get<int>("gain"), 2);
  ConfigNode empty;
  empty = root.child("first");
  EXPECT_EQ(empty.get<int>("gain"), 1);
  a = ConfigNode();  // an empty node replaces, never erases
  EXPECT_FALSE(a.valid());
  EXPECT_EQ(root.child("first").get<int>("gain"), 1);
  EXPECT_EQ(root.child("second").get<int>("gain"), 2);
}

TEST(ConfigNodeErrors, WrongKindsNameFileLineItemAndKey) {
  const ConfigNode root = ConfigNode::loadString(
      "k: abc\n"           // 1
      "list: [1, 2]\n"     // 2
      "map: {a: 1}\n"      // 3
      "v: [1, ~, 3]\n"     // 4
      "w: [1, abc]\n"      // 5
      "levels: {a: 1}\n"   // 6
      "n: 2147483648\n",   // 7
      "cfg.yaml").withContext("task 'ee'");
  EXPECT_EQ(configError([&] { root.get<double>("k"); }), "cfg.yaml:1: task 'ee': key 'k': expected a number, got 'abc'");
  EXPECT_EQ(configError([&] { root.get<int>("k", 3); }), "cfg.yaml:1: task 'ee': key 'k': expected an integer, got 'abc'");
  EXPECT_EQ(configError([&] { root.get<bool>("k"); }), "cfg.yaml:1: task 'ee': key 'k': expected true or false, got 'abc'");
  EXPECT_EQ(configError([&] { root.get<std::string>("list"); }), "cfg.yaml:2: task 'ee': key 'list': expected a string, got a list");
  EXPECT_EQ(configError([&] { root.get<double>("map"); }), "cfg.yaml:3: task 'ee': key 'map': expected a number, got a map");
  EXPECT_EQ(configError([&] { root.vector("v", 3); }), "cfg.yaml:4: task 'ee': key 'v': expected a number, got nothing");
  EXPECT_EQ(configError([&] { root.vector("w", -1); }), "cfg.yaml:5: task 'ee': key 'w': expected a number, got 'abc'");
  EXPECT_EQ(configError([&] { root.vector("map", 3); }), "cfg.yaml:3: task 'ee': key 'map': expected a list of numbers, got a map");
  EXPECT_EQ(configError([&] { root.sequence("levels", "level"); }), "cfg.yaml:6: task 'ee': key 'levels': expected a list, got a map");
  EXPECT_EQ(configError([&] { root.get<int>("n"); }), "cfg.yaml:7: task 'ee': key 'n': expected an integer, got '2147483648'");
}

TEST(ConfigNodeErrors, AListOrMapUsedAsAKeyIsAnErrorAtItsLine) {
  const ConfigNode root = ConfigNode::loadString(
      "gain: 1\n"
      "? [a, b]\n"
      ": 2\n",
      "keys.yaml").withContext("task 'ee'");
  const std::string expected = "keys.yaml:2: task 'ee': expected a key name, got a list as a key";
  EXPECT_EQ(configError([&] { root.get<int>("weight", 1); }), expected);
  EXPECT_EQ(configError([&] { root.has("other"); }), expected);
  EXPECT_EQ(configError([&] { root.entries(); }), expected);
  EXPECT_EQ(configError([&] { root.checkNoUnknownKeys(); }), expected);
  const ConfigNode map_key = ConfigNode::loadString("{{a: 1}: 2}", "m.yaml");
  EXPECT_EQ(configError([&] { map_key.get<int>("x", 0); }), "m.yaml:1: expected a key name, got a map as a key");
}

TEST(ConfigNodeErrors, AYamlCppExceptionBecomesAConfigErrorAtItsLine) {
  const ConfigNode root = ConfigNode::loadString("joints:\n  - {a: 1}\n", "posture.yaml");
  try {
    root.yaml()["joints"][0].as<std::string>();  // what a plugin walking the tree itself might do
    FAIL() << "yaml-cpp converted a map to a string";
  } catch (const YAML::Exception& e) {
    const std::string message = ConfigNode::yamlError(root.file(), e).what();
    EXPECT_EQ(message.rfind("posture.yaml:2: a value of the wrong kind", 0), 0u) << message;
  }
}

TEST(ConfigNodeErrors, LongScalarsAreShortenedInMessages) {
  const ConfigNode root = ConfigNode::loadString("k: " + std::string(5000, 'x') + "\n", "long.yaml");
  EXPECT_EQ(configError([&] { root.get<double>("k"); }),
            "long.yaml:1: key 'k': expected a number, got '" + std::string(37, 'x') + "...'");
}

TEST(ConfigNodeBoundedInt, InsideTheRangeOrAClearError) {
  const ConfigNode root = ConfigNode::loadString("facets: 8\nhuge: 2147483647\nlow: -1\n", "b.yaml");
  EXPECT_EQ(root.boundedInt("facets", 4, 3, 64), 8);
  EXPECT_EQ(root.boundedInt("absent", 4, 3, 64), 4);
  EXPECT_EQ(configError([&] { root.boundedInt("huge", 4, 3, 64); }),
            "b.yaml:2: key 'huge': must be between 3 and 64, got 2147483647");
  EXPECT_EQ(configError([&] { root.boundedInt("low", 4, 0, 10); }), "b.yaml:3: key 'low': must be between 0 and 10, got -1");
}

TEST(ConfigNodeLoadFile, ADirectoryIsNamedAsSuch) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_EQ(configError([&] { ConfigNode::loadFile(dir); }), dir + ": is a directory, not a YAML file");
  const std::string missing = dir + "/hierarch_no_such_file_" + std::to_string(::getpid()) + ".yaml";
  EXPECT_EQ(configError([&] { ConfigNode::loadFile(missing); }), missing + ": cannot open the file");
}

}  // namespace
}  // namespace hierarch
