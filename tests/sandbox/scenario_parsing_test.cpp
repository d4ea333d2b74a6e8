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

TEST(ScenarioParsing, PhysicsSubstepsAreBounded) {
  std::string e = loadError("zero.yaml", "duration: 1\nphysics_substeps: 0\n");
  EXPECT_NE(e.find("zero.yaml:3: key 'physics_substeps': an integer in [1, 100], got 0"), std::string::npos) << e;
  e = loadError("many.yaml", "duration: 1\nphysics_substeps: 1000\n");
  EXPECT_NE(e.find("got 1000"), std::string::npos) << e;
  e = loadError("half.yaml", "duration: 1\nphysics_substeps: 2.5\n");
  EXPECT_NE(e.find("half.yaml:3"), std::string::npos) << e;
  EXPECT_EQ(hierarch::sandbox::loadScenario(writeScenario("ten.yaml", "duration: 1\nphysics_substeps: 10\n")).physics_substeps, 10);
}

TEST(ScenarioParsing, DurationsMustBeFiniteAndBounded) {
  // `duration: inf` or 1e6 ran (practically) forever.
  std::string e = loadError("inf.yaml", "duration: .inf\n");
  EXPECT_NE(e.find("inf.yaml:2: key 'duration': must be a finite number, got inf"), std::string::npos) << e;
  e = loadError("long.yaml", "duration: 1e6\n");
  EXPECT_NE(e.find("long.yaml:2: key 'duration': at most 600 s, got 1e+06"), std::string::npos) << e;
  e = loadError("nan.yaml", "duration: .nan\n");
  EXPECT_NE(e.find("nan.yaml:2: key 'duration': must be a finite number, got nan"), std::string::npos) << e;
  EXPECT_NO_THROW(hierarch::sandbox::loadScenario(writeScenario("max.yaml", "duration: 600\n")));
  // Event times and ramps too.
  e = loadError("at_inf.yaml", "duration: 1\ntimeline:\n  - at: .inf\n    delete: {task: elbow}\n");
  EXPECT_NE(e.find("at_inf.yaml:4: "), std::string::npos) << e;
  EXPECT_NE(e.find("key 'at': must be finite and >= 0"), std::string::npos) << e;
  e = loadError("ramp_inf.yaml", "duration: 1\ntimeline:\n  - at: 0.5\n    delete: {task: elbow, duration: .inf}\n");
  EXPECT_NE(e.find("ramp_inf.yaml:5: "), std::string::npos) << e;
  EXPECT_NE(e.find("key 'duration': must be finite and >= 0, got inf"), std::string::npos) << e;
  e = loadError("level.yaml", "duration: 1\ntimeline:\n  - at: 0.5\n    insert: {task: elbow, level: 2147483647}\n");
  EXPECT_NE(e.find("key 'level': a deleted task comes back at its own level"), std::string::npos) << e;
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

// `robot_colliders:` (collision primitives for mesh-only models such as iCub).
TEST(ScenarioParsing, RobotCollidersAreReadAndCheckedWithFileAndLine) {
  const std::string path = writeScenario(
      "colliders.yaml",
      "robot_colliders:\n"
      "  - {frame: lwr_ee, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, 0.005, 0.01]}\n"
      "  - {frame: lwr_link_7, type: sphere, radius: 0.03, pose: [0, 0, 0.1, 0, 0, 0.7071068, 0.7071068]}\n"
      "  - {frame: lwr_link_6, type: cylinder, radius: 0.02, length: 0.1}\n");
  const auto s = hierarch::sandbox::loadScenario(path);
  ASSERT_EQ(s.robot_colliders.size(), 3u);
  using Type = hierarch::sandbox::RobotColliderSpec::Type;
  const auto& box = s.robot_colliders[0];
  EXPECT_EQ(box.frame, "lwr_ee");
  EXPECT_EQ(box.type, Type::Box);
  EXPECT_TRUE(box.size.isApprox(hierarch::Vector3(0.16, 0.072, 0.02)));
  EXPECT_TRUE(box.pose.translation.isApprox(hierarch::Vector3(0.0265, 0.005, 0.01)));
  EXPECT_TRUE(box.pose.rotation.isIdentity());
  EXPECT_EQ(s.robot_colliders[1].type, Type::Sphere);
  EXPECT_DOUBLE_EQ(s.robot_colliders[1].radius, 0.03);
  EXPECT_NEAR(s.robot_colliders[1].pose.rotation(1, 0), 1.0, 1e-6);  // 90 deg about z: x -> y
  EXPECT_EQ(s.robot_colliders[2].type, Type::Cylinder);
  EXPECT_DOUBLE_EQ(s.robot_colliders[2].length, 0.1);
  EXPECT_TRUE(s.robot_colliders[2].pose.translation.isZero());

  std::string e = loadError("collider_type.yaml", "robot_colliders:\n  - {frame: lwr_ee, type: mesh}\n");
  EXPECT_NE(e.find("collider_type.yaml:3: robot collider #1: key 'type': unknown collider type 'mesh'; known: box, "
                   "sphere, cylinder"),
            std::string::npos) << e;
  e = loadError("collider_size.yaml",
                "robot_colliders:\n  - {frame: lwr_ee, type: box, size: [0.1, 0.05, 0.02]}\n"
                "  - {frame: lwr_ee, type: box, size: [0.1, 0, 0.02]}\n");
  EXPECT_NE(e.find("collider_size.yaml:4: robot collider #2: key 'size': every extent must be > 0"),
            std::string::npos) << e;
  e = loadError("collider_pose.yaml", "robot_colliders:\n  - {frame: lwr_ee, type: sphere, radius: 0.1, pose: [0, 0]}\n");
  EXPECT_NE(e.find("collider_pose.yaml:3: "), std::string::npos) << e;
  EXPECT_NE(e.find("expected [x y z] or [x y z qx qy qz qw] (in the frame), got 2 numbers"), std::string::npos) << e;
  e = loadError("collider_key.yaml", "robot_colliders:\n  - {frame: lwr_ee, type: sphere, radius: 0.1, sise: 1}\n");
  EXPECT_NE(e.find("collider_key.yaml:3: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'sise'"), std::string::npos) << e;
  e = loadError("collider_radius.yaml", "robot_colliders:\n  - {frame: lwr_ee, type: cylinder, radius: 0.1}\n");
  EXPECT_NE(e.find("collider_radius.yaml:3: "), std::string::npos) << e;
  EXPECT_NE(e.find("'length'"), std::string::npos) << e;
  e = loadError("collider_list.yaml", "robot_colliders: {frame: lwr_ee}\n");
  EXPECT_NE(e.find("collider_list.yaml:2: "), std::string::npos) << e;
  EXPECT_NE(e.find("expected a list"), std::string::npos) << e;
  // Frames are checked against the robot when the scenario runs.
  e = runError("collider_frame.yaml", "duration: 1\nrobot_colliders:\n  - {frame: lwr_e, type: sphere, radius: 0.02}\n");
  EXPECT_NE(e.find("collider_frame.yaml:4: robot collider #1: key 'frame': unknown robot frame 'lwr_e' (did you mean "
                   "'lwr_ee'?)"),
            std::string::npos) << e;
}

// The iCub scenarios load without the model (the URDF is read when they run):
// two sole boxes and the feet rectangles on them, `center` off the frame.
TEST(ScenarioParsing, IcubScenariosAndFootCenters) {
  for (const char* f : {"h2a_com_sinusoid.yaml", "h3_min_torque_f0.yaml", "h3_min_torque_min_torque.yaml",
                        "h3_min_torque_min_torque_bounded.yaml"}) {
    const auto s = hierarch::sandbox::loadScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/icub/" + f);
    ASSERT_EQ(s.robot_colliders.size(), 2u) << f;
    ASSERT_EQ(s.feet.size(), 2u) << f;
    EXPECT_EQ(s.robot_colliders[0].frame, "l_sole") << f;
    EXPECT_TRUE(s.robot_colliders[0].size.isApprox(hierarch::Vector3(0.16, 0.072, 0.02))) << f;
    EXPECT_DOUBLE_EQ(s.feet[0].center_x, 0.0265) << f;
    EXPECT_DOUBLE_EQ(s.feet[0].center_y, 0.005) << f;
    EXPECT_DOUBLE_EQ(s.feet[1].center_y, -0.005) << f;
  }
  const std::string e = loadError("foot_center.yaml", "feet:\n  - {frame: lwr_ee, size: [0.1, 0.05], center: [0.1]}\n");
  EXPECT_NE(e.find("foot_center.yaml:3: "), std::string::npos) << e;
  EXPECT_NE(e.find("'center'"), std::string::npos) << e;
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
  EXPECT_EQ(s.estimation_contacts[3].frame, "l_forearm_bottom");
  ASSERT_EQ(s.arm_forces.size(), 2u);
  EXPECT_DOUBLE_EQ(s.arm_forces[0].value, 15.0);
  EXPECT_EQ(s.states.size(), 5u);
}

}  // namespace

TEST(ScenarioParsing, ForceTaskEntriesAreChecked) {
  // Structure: unknown states and keys at load time ...
  std::string e = loadError("ft_state.yaml",
                            "force_tasks:\n  - {task: elbow, object: floor, states: [press]}\nstates:\n  - name: idle\n");
  EXPECT_NE(e.find("ft_state.yaml:3: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown state 'press'"), std::string::npos) << e;
  e = loadError("ft_key.yaml", "force_tasks:\n  - {task: elbow, object: floor, setle: 1}\n");
  EXPECT_NE(e.find("unknown key 'setle'"), std::string::npos) << e;
  // ... names against the controller and the scene when run: a task without a force measurement.
  e = runError("ft_task.yaml",
               "duration: 1\nscene:\n  - {name: floor, type: plane}\nforce_tasks:\n  - {task: elbow, object: floor}\n");
  EXPECT_NE(e.find("ft_task.yaml:6: "), std::string::npos) << e;
  EXPECT_NE(e.find("takes no force measurement"), std::string::npos) << e;
  e = runError("ft_object.yaml", "duration: 1\nforce_tasks:\n  - {task: elbow, frame: lwr_ee, object: flor}\n");
  EXPECT_NE(e.find("unknown scene object 'flor'"), std::string::npos) << e;
}
