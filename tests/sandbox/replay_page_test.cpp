// The replay page's data (docs/replay.md): the log columns it reads, checked
// against the runs that write them (K1's target and frame columns, H1's
// per-link floor contacts against the robot's weight), scene.json, and the
// page writer on a run directory with stand-in assets (decimation, constant
// columns, escaping, errors that name the file).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hierarch/sandbox/log_table.hpp"
#include "hierarch/sandbox/replay_log_data.hpp"
#include "hierarch/sandbox/replay_page.hpp"
#include "support/scenario_run.hpp"

namespace {

namespace fs = std::filesystem;
using hierarch::sandbox::LogTable;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path freshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ReplayColumns, K1TargetIsTheTasksOwnAndTheFramePathMoves) {
  const auto r = hierarch::test::runShippedScenario("k1_priority_switching", 0.5);
  const LogTable log = LogTable::read(r.log_csv);
  const int tx = log.column("target_end_effector_x"), tz = log.column("target_end_effector_z");
  const int px = log.column("pos_end_effector_x"), ex = log.column("ee_x");
  ASSERT_GE(tx, 0);
  ASSERT_GE(px, 0);
  ASSERT_EQ(log.column("contact_obstacle_0_fx"), -1) << "the obstacle plane has no contact (collision: false)";
  for (int row = 0; row < log.numRows(); row += 50) {
    // k1_controller.yaml's static target, recovered as frame position + task error.
    EXPECT_NEAR(log.at(row, tx), -0.2, 1e-6) << "row " << row;
    EXPECT_NEAR(log.at(row, tz), 0.3, 1e-6) << "row " << row;
    EXPECT_DOUBLE_EQ(log.at(row, px), log.at(row, ex)) << "ee_frame is the task's frame, lwr_ee";
  }
  EXPECT_GT(std::abs(log.at(log.numRows() - 1, px) - log.at(0, px)), 0.01);

  const std::string scene = readText(r.scene_json);
  for (const char* piece : {"\"urdf\": \"<?xml", "\"base\": \"fixed\"", "\"column\": \"q_lwr_joint_1\"",
                            "\"type\": \"plane\"", "\"name\": \"end_effector\"", "\"has_target\": true",
                            "\"hierarchy\": \"elbow\u25B7end_effector\u25B7posture\""})
    EXPECT_NE(scene.find(piece), std::string::npos) << piece << "\n" << scene.substr(0, 400);
}

TEST(ReplayColumns, H1FloorContactsCarryTheRobotsWeightUnderTheSoles) {
  const auto r = hierarch::test::runShippedScenario("h1_table_push_t008", 0.6);
  const LogTable log = LogTable::read(r.log_csv);
  const int total = log.column("force_floor");
  ASSERT_GE(total, 0);
  const int row = log.numRows() - 1;
  double fz = 0.0;
  int feet = 0;
  for (int k = 0; k < 4; ++k) {
    const int c = log.column("contact_floor_" + std::to_string(k) + "_fz");
    ASSERT_GE(c, 0);
    if (std::isnan(log.at(row, c))) continue;
    ++feet;
    fz += log.at(row, c);
    EXPECT_NEAR(log.at(row, c + 3), 0.0, 1e-3) << "slot " << k << ": a floor contact point lies on the floor";
  }
  EXPECT_EQ(feet, 2) << "both feet, nothing else, on the floor";
  // The slots' vertical forces are Bullet's normal forces on the floor (force_floor) to 1 %.
  EXPECT_NEAR(fz, log.at(row, total), 0.01 * log.at(row, total));
  EXPECT_GT(fz, 100.0);
  const std::string scene = readText(r.scene_json);
  for (const char* piece : {"\"base\": \"floating\"", "\"base_columns\"", "\"q0\"", "\"type\": \"spring_table\"",
                            "\"height_column\": \"table_height_table\"", "\"objects\"", "\"floor\"", "\"rh_reaching\""})
    EXPECT_NE(scene.find(piece), std::string::npos) << piece;
}

/// A run directory: a log at 1 kHz over 0.1 s (a constant column, a NaN, a
/// column the page does not carry), scene.json, events.csv.
fs::path syntheticRun() {
  const fs::path dir = freshDirectory("hierarch_replay_page_test_run");
  std::ofstream log(dir / "log.csv");
  log << "time,q_a,err_t,alpha_t_t,tau_a\n";
  for (int k = 0; k <= 100; ++k) log << k * 0.001 << "," << k * 0.01 << "," << (k == 50 ? "nan" : "0.5") << ",1,7\n";
  std::ofstream(dir / "scene.json") << "{\"scenario\": \"s\", \"robot\": {\"urdf\": \"<robot name='r'></robot>\"}}\n";
  std::ofstream(dir / "events.csv") << "time,event\n0.05,\"state 'press'\"\n";
  return dir;
}

fs::path standInAssets() {
  const fs::path dir = freshDirectory("hierarch_replay_page_test_assets");
  std::ofstream(dir / "page.html") << "<html><script type=\"application/json\">/*HIERARCH_REPLAY_DATA*/</script>"
                                      "<script>/*HIERARCH_REPLAY_SCRIPT*/</script></html>\n";
  std::ofstream(dir / "replay.js") << "var end = \"</script>\";\n";
  return dir;
}

TEST(ReplayPage, CarriesTheDrawnColumnsDecimatedAndEscaped) {
  hierarch::sandbox::ReplayPageOptions options;
  options.assets_dir = standInAssets().string();
  options.rate_hz = 100.0;
  const auto page = hierarch::sandbox::writeReplayPage(syntheticRun().string(), options);
  EXPECT_EQ(page.rows, 11);  // t = 0, 0.01, ..., 0.1
  const std::string html = readText(page.path);
  EXPECT_EQ(html.size(), page.bytes);
  EXPECT_NE(html.find("\"time\":[0,0.01,0.02,0.03,0.04,0.05,0.06,0.07,0.08,0.09,0.1]"), std::string::npos) << html;
  EXPECT_NE(html.find("\"q_a\":[0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1]"), std::string::npos) << html;
  EXPECT_NE(html.find("\"err_t\":[0.5,0.5,0.5,0.5,0.5,null,0.5,0.5,0.5,0.5,0.5]"), std::string::npos) << html;
  EXPECT_NE(html.find("\"alpha_t_t\":1"), std::string::npos) << "a constant column is one number";
  EXPECT_EQ(html.find("tau_a"), std::string::npos) << "torques are not drawn";
  EXPECT_NE(html.find("{\"time\":0.05,\"text\":\"state 'press'\"}"), std::string::npos) << html;
  EXPECT_NE(html.find("<robot name='r'><\\/robot>"), std::string::npos) << "the URDF cannot close the data element";
  EXPECT_NE(html.find("\"<\\/script>\""), std::string::npos) << "the script cannot close its element";
  EXPECT_EQ(html.find("/*HIERARCH_REPLAY_"), std::string::npos);
}

TEST(ReplayPage, ADirectoryWithoutALogIsAnErrorNamingTheFile) {
  hierarch::sandbox::ReplayPageOptions options;
  options.assets_dir = standInAssets().string();
  const fs::path empty = freshDirectory("hierarch_replay_page_test_empty");
  try {
    hierarch::sandbox::writeReplayPage(empty.string(), options);
    FAIL() << "expected a ReplayError";
  } catch (const hierarch::sandbox::ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find((empty / "log.csv").string() + ": no such file"), std::string::npos) << e.what();
  }
  const fs::path run = syntheticRun();
  fs::remove(run / "scene.json");
  try {
    hierarch::sandbox::writeReplayPage(run.string(), options);
    FAIL() << "expected a ReplayError";
  } catch (const hierarch::sandbox::ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.json: cannot read"), std::string::npos) << e.what();
  }
}

}  // namespace
