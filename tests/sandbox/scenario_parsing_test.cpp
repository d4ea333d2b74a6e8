// Scenario files: structural mistakes and bad names are ConfigErrors that
// name the file and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hierarch/config/config_error.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/simulation_runner.hpp"

namespace {

using hierarch::ConfigError;

std::string writeScenario(const std::string& name, const std::string& body) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hierarch_scenario_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << "controller: " << HIERARCH_SCENARIOS_DIR << "/k1_controller.yaml\n" << body;
  return path.string();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string loadError(const std::string& name, const std::string& body) {
  const std::string path = writeScenario(name, body);
  return errorOf([&] { hierarch::sandbox::loadScenario(path); });
}

std::string runError(const std::string& name, const std::string& body) {
  const std::string path = writeScenario(name, body);
  hierarch::sandbox::RunOptions options;
  options.plots = false;
  options.duration = 0.002;
  options.out_dir = (std::filesystem::temp_directory_path() / "hierarch_scenario_test" / "out").string();
  return errorOf([&] { hierarch::sandbox::runScenario(path, options); });
}

TEST(ScenarioParsing, ShippedScenariosLoad) {
  for (const char* f : {"k1_priority_switching.yaml", "k1g_priority_switching_gravity.yaml"}) {
    const auto s = hierarch::sandbox::loadScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/" + f);
    EXPECT_EQ(s.timeline.size(), 4u) << f;
    EXPECT_DOUBLE_EQ(s.duration, 32.0);
  }
  for (const char* f : {"k3_ghc_vs_hqp.yaml", "k3_lemniscate.yaml", "k4_ghc_vs_weighted.yaml",
                        "k4_weighted_ratio_1e-1.yaml", "k4_weighted_ratio_1e-3.yaml"})
    EXPECT_NO_THROW(hierarch::sandbox::loadScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/" + f)) << f;
}

TEST(ScenarioParsing, UnknownTopLevelKeyNamesFileAndLine) {
  const std::string e = loadError("unknown_key.yaml", "duration: 1\ndurration: 2\n");
  EXPECT_NE(e.find("unknown_key.yaml:3: unknown key 'durration' (did you mean 'duration'?)"), std::string::npos) << e;
}

TEST(ScenarioParsing, UnknownEventKeyAndKind) {
  std::string e = loadError("event_key.yaml", "timeline:\n  - at: 1\n    transition: {task_i: elbow, task_j: posture, to: 1, duraton: 1}\n");
  EXPECT_NE(e.find("event_key.yaml:4: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'duraton'"), std::string::npos) << e;
  e = loadError("event_kind.yaml", "timeline:\n  - at: 1\n    teleport: {task: elbow}\n");
  EXPECT_NE(e.find("event_kind.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("event_kind.yaml:4: timeline event #1: unknown key 'teleport'"), std::string::npos) << e;
  e = loadError("alpha_range.yaml", "timeline:\n  - at: 1\n    transition: {task_i: elbow, task_j: posture, to: 2}\n");
  EXPECT_NE(e.find("alpha_range.yaml:4: "), std::string::npos) << e;
  EXPECT_NE(e.find("alpha must be in [0, 1]"), std::string::npos) << e;
}

TEST(ScenarioParsing, BadSceneObjectAndStateMachine) {
  std::string e = loadError("scene.yaml", "scene:\n  - name: t\n    type: spring_tabel\n");
  EXPECT_NE(e.find("scene.yaml:4: scene object 't': key 'type': unknown scene object type 'spring_tabel'"),
            std::string::npos) << e;
  e = loadError("states.yaml", "states:\n  - name: a\n    transitions:\n      - {to: b, after: 1}\n");
  EXPECT_NE(e.find("states.yaml:5: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown state 'b'"), std::string::npos) << e;
}

TEST(ScenarioParsing, BadTaskNamesAreFoundAgainstTheController) {
  std::string e = runError("task.yaml", "duration: 1\ntimeline:\n  - at: 0.5\n    set_target: {task: elbw, value: [0, 0, 1]}\n");
  EXPECT_NE(e.find("task.yaml:5: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown task 'elbw' (did you mean 'elbow'?)"), std::string::npos) << e;
  e = runError("size.yaml", "duration: 1\ntimeline:\n  - at: 0.5\n    set_target: {task: elbow, value: [0, 1]}\n");
  EXPECT_NE(e.find("size.yaml:5: "), std::string::npos) << e;
  EXPECT_NE(e.find("takes 3 numbers, got 2"), std::string::npos) << e;
  e = runError("levels.yaml",
               "duration: 1\ntimeline:\n  - at: 0.5\n    hierarchy: {levels: [[elbow], [end_effector]], duration: 1}\n");
  EXPECT_NE(e.find("levels.yaml:5: "), std::string::npos) << e;
  EXPECT_NE(e.find("task 'posture' is in no level"), std::string::npos) << e;
  e = runError("frame.yaml",
               "duration: 1\nscene:\n  - {name: floor, type: plane}\nforce_reference: {frame: lwr_eee, object: floor, value: 5}\n");
  EXPECT_NE(e.find("frame.yaml:5: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown robot frame 'lwr_eee'"), std::string::npos) << e;
}

// H2(b): the list form of wrench_estimation and arm_force_regulation.
TEST(ScenarioParsing, WrenchEstimationListAndArmForces) {
  std::string e = loadError("est_both.yaml",
                            "ft_sensors: [a]\nwrench_estimation:\n  sensor: a\n  contacts:\n    - {frame: f, object: o}\n");
  EXPECT_NE(e.find("est_both.yaml:4: "), std::string::npos) << e;
  EXPECT_NE(e.find("not both"), std::string::npos) << e;
  e = loadError("est_type.yaml", "ft_sensors: [a]\nwrench_estimation:\n  contacts:\n    - {frame: f, type: torque, object: o}\n");
  EXPECT_NE(e.find("est_type.yaml:5: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown contact type 'torque'"), std::string::npos) << e;
  e = loadError("est_twice.yaml",
                "ft_sensors: [a]\nwrench_estimation:\n  contacts:\n    - {frame: f, object: o}\n    - {frame: f, object: o}\n");
  EXPECT_NE(e.find("est_twice.yaml:6: "), std::string::npos) << e;
  EXPECT_NE(e.find("listed twice"), std::string::npos) << e;
  e = loadError("est_nosensors.yaml", "wrench_estimation:\n  contacts:\n    - {frame: f, object: o}\n");
  EXPECT_NE(e.find("est_nosensors.yaml:3: "), std::string::npos) << e;
  EXPECT_NE(e.find("ft_sensors"), std::string::npos) << e;
  e = loadError("arm_value.yaml", "arm_force_regulation:\n  - {frame: f, object: o, value: -3}\n");
  EXPECT_NE(e.find("arm_value.yaml:3: "), std::string::npos) << e;
  EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
  e = loadError("arm_key.yaml", "arm_force_regulation:\n  - {frame: f, object: o, value: 3, setle: 1}\n");
  EXPECT_NE(e.find("arm_key.yaml:3: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'setle'"), std::string::npos) << e;
  const auto s = hierarch::sandbox::loadScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/h2b_arms_on_table.yaml");
  ASSERT_EQ(s.estimation_contacts.size(), 4u);
  EXPECT_EQ(s.estimation_contacts[0].type, "wrench");
  EXPECT_EQ(s.estimation_contacts[3].frame, "l_forearm");
  ASSERT_EQ(s.arm_forces.size(), 2u);
  EXPECT_DOUBLE_EQ(s.arm_forces[0].value, 15.0);
  EXPECT_EQ(s.states.size(), 5u);
}

}  // namespace
