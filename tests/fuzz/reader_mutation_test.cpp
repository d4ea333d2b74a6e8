// Seeded, bounded mutation testing of the readers: the shipped controller
// configurations, a state file and URDFs, each mutated at random (lines
// deleted, duplicated or swapped; scalars replaced by huge numbers, NaN,
// infinities, strings, lists, maps, nothing). Every mutant must either load or
// throw one of the project's error types (ConfigError, ModelError,
// RegistryError) with a non-empty message; any other exception fails the
// test, a crash or a hang fails it too (ctest's timeout). A configuration that
// loads also runs one control step. Fixed seeds: a failure names the seed and
// the mutant, and reproduces.
#include <gtest/gtest.h>

#include <filesystem>

#include <cstdio>
#include <functional>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/problem/robot_state_reader.hpp"
#include "hierarch/registry/plugin_registry.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

constexpr unsigned kSeed = 20261216;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

/// One random mutation of a YAML or XML text, and what it did.
class Mutator {
 public:
  Mutator(unsigned seed, bool xml) : rng_(seed), xml_(xml) {}

  std::string mutate(const std::string& text, std::string& what) {
    std::vector<std::string> lines = splitLines(text);
    if (lines.empty()) return text;
    const int count = 1 + pick(3);  // one to three mutations
    what.clear();
    for (int m = 0; m < count; ++m) {
      const std::size_t i = static_cast<std::size_t>(pick(static_cast<int>(lines.size())));
      switch (pick(5)) {
        case 0:
          what += "delete line " + std::to_string(i + 1) + "; ";
          lines.erase(lines.begin() + static_cast<long>(i));
          if (lines.empty()) lines.push_back("");
          break;
        case 1:
          what += "duplicate line " + std::to_string(i + 1) + "; ";
          lines.insert(lines.begin() + static_cast<long>(i), lines[i]);
          break;
        case 2: {
          const std::size_t j = static_cast<std::size_t>(pick(static_cast<int>(lines.size())));
          what += "swap lines " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + "; ";
          std::swap(lines[i], lines[j]);
          break;
        }
        default:
          lines[i] = replaceValue(lines[i]);
          what += "line " + std::to_string(i + 1) + " -> '" + lines[i] + "'; ";
      }
    }
    return joinLines(lines);
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  /// Replaces the value of a line: after ": " in YAML, inside a quoted attribute in XML.
  std::string replaceValue(const std::string& line) {
    static const std::vector<std::string> yaml_values = {
        "1e308", "-1e308", "2147483647", "-2147483648", "99999999999", "1e8", ".nan", ".inf", "-.inf", "abc",
        "[1, 2]", "[]", "{a: 1}", "{}", "~", "\"\"", "-1", "0", "[[[[1]]]]", "[.nan, .inf, 1e308]", "{? [a]: 1}"};
    static const std::vector<std::string> xml_values = {"1e308", "nan", "inf", "-1", "abc", "", "0 0 0", "1 2",
                                                        "-1e308 0 0", "lwr_link_3", "base", "world"};
    const std::vector<std::string>& values = xml_ ? xml_values : yaml_values;
    const std::string value = values[static_cast<std::size_t>(pick(static_cast<int>(values.size())))];
    if (xml_) {
      std::vector<std::size_t> quotes;
      for (std::size_t k = 0; k < line.size(); ++k)
        if (line[k] == '"' || line[k] == '\'') quotes.push_back(k);
      if (quotes.size() < 2) return line + value;
      const std::size_t q = 2 * static_cast<std::size_t>(pick(static_cast<int>(quotes.size() / 2)));
      return line.substr(0, quotes[q] + 1) + value + line.substr(quotes[q + 1]);
    }
    const std::size_t colon = line.find(": ");
    if (colon != std::string::npos) return line.substr(0, colon + 2) + value;
    const std::size_t dash = line.find("- ");
    if (dash != std::string::npos) return line.substr(0, dash + 2) + value;
    return line + value;
  }

  std::mt19937 rng_;
  bool xml_;
};

/// Runs `load` on each mutant; fails on anything but success or a project error.
template <typename Load>
void fuzz(const std::string& name, const std::string& original, bool xml, int mutants, Load&& load) {
  // Seeded by the file's name, not its path: every checkout mutates alike
  // (a path-dependent seed gave each clone of the project other mutants).
  const std::string file_name = std::filesystem::path(name).filename().string();
  Mutator mutator(kSeed + static_cast<unsigned>(std::hash<std::string>()(file_name) % 1000), xml);
  int loaded = 0, rejected = 0;
  for (int k = 0; k < mutants; ++k) {
    std::string what;
    const std::string text = mutator.mutate(original, what);
    const std::string trace = name + " mutant " + std::to_string(k) + ": " + what;
    try {
      load(text);
      ++loaded;
    } catch (const ConfigError& e) {
      EXPECT_GT(std::string(e.what()).size(), 0u) << trace;
      ++rejected;
    } catch (const ModelError& e) {
      EXPECT_GT(std::string(e.what()).size(), 0u) << trace;
      ++rejected;
    } catch (const RegistryError& e) {
      EXPECT_GT(std::string(e.what()).size(), 0u) << trace;
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << trace << "\nescaped as " << typeid(e).name() << ": " << e.what() << "\n--- mutant ---\n" << text;
    }
  }
  // The mutations must bite: some mutants are rejected.
  EXPECT_GT(rejected, 0) << name;
  std::printf("%s: %d mutants, %d loaded, %d rejected\n", name.c_str(), mutants, loaded, rejected);
}

void loadAndStep(const std::string& text, const std::string& path) {
  // Named after the real file: relative URDF paths resolve as for the file.
  std::unique_ptr<Controller> c = Controller::fromConfig(ConfigNode::loadString(text, path));
  const Command& command = c->update(c->initialState(), 0.0);
  (void)command;  // any status is fine; no crash, no stray exception
}

TEST(ReaderMutation, KukaControllerConfiguration) {
  const std::string path = std::string(HIERARCH_CONFIGS_DIR) + "/kuka_lwr4.yaml";
  fuzz("kuka_lwr4.yaml", readFile(path), false, 70, [&](const std::string& text) { loadAndStep(text, path); });
}

TEST(ReaderMutation, HumanoidControllerConfiguration) {
  const std::string path = std::string(HIERARCH_CONFIGS_DIR) + "/humanoid32_standing.yaml";
  fuzz("humanoid32_standing.yaml", readFile(path), false, 40, [&](const std::string& text) { loadAndStep(text, path); });
}

TEST(ReaderMutation, StateFile) {
  const Model humanoid = buildModelFromUrdfFile(test::projectModel("humanoid32"));
  const std::string state =
      "base_pose: [0, 0, 0.62, 0, 0, 0, 1]\n"
      "joints:\n"
      "  l_hip_pitch: -0.2\n"
      "  l_knee: 0.4\n"
      "  r_knee: 0.4\n"
      "v: 0\n";
  ASSERT_NO_THROW(readRobotState(humanoid, ConfigNode::loadString(state, "state.yaml")));
  fuzz("state.yaml", state, false, 40,
       [&](const std::string& text) { readRobotState(humanoid, ConfigNode::loadString(text, "state.yaml")); });
}

TEST(ReaderMutation, Urdf) {
  for (const std::string& path : {test::testDataFile("three_link.urdf"), test::projectModel("kuka_lwr4")}) {
    const std::string xml = readFile(path);
    fuzz(path, xml, true, 30, [&](const std::string& text) {
      const Model model = buildModelFromUrdfString(text, {}, path);
      Data data(model);
      (void)data;
    });
  }
}

}  // namespace
}  // namespace hierarch
