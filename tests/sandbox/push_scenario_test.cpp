// Pushes (issue 14): the `pushes:` section's parsing, the force applied to
// Bullet (its integral over a push is the impulse), the judgement of each
// push, and the first pushes of scenario H5 survived by the balancing
// controller (the full 10-minute run is a documented command: docs/results.md, H5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hierarch/sandbox/log_table.hpp"
#include "hierarch/sandbox/push_sequence.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/simulation_log.hpp"
#include "hierarch/sandbox/yaml_overrides.hpp"
#include "support/config_error_message.hpp"
#include "support/scenario_run.hpp"

namespace hierarch::sandbox {
namespace {

PushSequence parse(const std::string& yaml, double end = 100.0) {
  return parsePushSequence(ConfigNode::loadString(yaml, "pushes.yaml"), end);
}

TEST(PushSequence, ListAndIncreasingRandomSequence) {
  const PushSequence s = parse(
      "frame: chest_link\nduration: 0.2\nlist: [{at: 0.5, impulse: [1, 2, 0]}]\n"
      "random: {start: 1, every: 2, impulse: [1, 3], seed: 4, order: increasing}\n",
      9.0);
  ASSERT_EQ(s.pushes.size(), 6u);  // 0.5, then 1, 3, 5, 7, 9
  EXPECT_DOUBLE_EQ(s.pushes[0].at, 0.5);
  EXPECT_DOUBLE_EQ(s.pushes[0].impulse.y(), 2.0);
  double previous = 0.0;
  for (std::size_t k = 1; k < s.pushes.size(); ++k) {
    const double size = s.pushes[k].impulse.norm();
    EXPECT_GE(size, 1.0);
    EXPECT_LE(size, 3.0);
    EXPECT_GE(size, previous);  // increasing
    EXPECT_DOUBLE_EQ(s.pushes[k].impulse.z(), 0.0);  // horizontal
    previous = size;
  }
  // The same seed draws the same sequence; another seed another one.
  const PushSequence again = parse("frame: chest_link\nrandom: {impulse: [1, 3], seed: 4, order: increasing}\n", 9.0);
  const PushSequence other = parse("frame: chest_link\nrandom: {impulse: [1, 3], seed: 5, order: increasing}\n", 9.0);
  EXPECT_EQ(again.pushes[2].impulse, s.pushes[3].impulse);
  EXPECT_NE(other.pushes[2].impulse, s.pushes[3].impulse);
}

TEST(PushSequence, ErrorsNameFileLineAndKey) {
  std::string m = test::configError([] { parse("frame: chest_link\nrandom: {impulse: [3, 1]}\n"); });
  EXPECT_NE(m.find("pushes.yaml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("0 <= min <= max"), std::string::npos) << m;
  m = test::configError([] { parse("frame: chest_link\nrandom: {impulse: [1, 2], order: biggest}\n"); });
  EXPECT_NE(m.find("'increasing'"), std::string::npos) << m;
  m = test::configError([] { parse("frame: chest_link\nrandom: {impulse: [1, 2], every: 1.0e-9}\n", 1e3); });
  EXPECT_NE(m.find("more than 100000 pushes"), std::string::npos) << m;
  m = test::configError([] { parse("frame: chest_link\nlist: [{at: 1, impulse: [1, 2]}]\n"); });
  EXPECT_NE(m.find("impulse"), std::string::npos) << m;
  m = test::configError([] { parse("frame: chest_link\njudge: {fall_height: 1.5}\n"); });
  EXPECT_NE(m.find("below 1"), std::string::npos) << m;
}

// The first four pushes of H5 (the smallest of the staircase): survived under tsid, each applied as impulse / duration for
// its duration, its outcome in events.csv.
TEST(PushScenario, H5FirstPushesAreSurvivedAndAppliedAsTheirImpulse) {
  const RunResult r = test::runShippedScenario("h5_pushes", 8.0);
  const RunMetrics& m = r.metrics;
  ASSERT_TRUE(m.has_pushes);
  EXPECT_EQ(m.pushes_judged, 4);
  EXPECT_EQ(m.pushes_survived, 4);
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  EXPECT_FALSE(m.fell);
  ASSERT_EQ(m.push_largest_survived.size(), 8u);
  int events = 0;
  for (const EventRecord& e : r.events) events += e.text.rfind("push ", 0) == 0 && e.text.find("survived") != std::string::npos;
  EXPECT_EQ(events, 4);
  // The logged force, integrated over each push, is its impulse.
  const Scenario scenario = loadScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/h5_pushes.yaml");
  const LogTable log = LogTable::read(r.log_csv);
  const int time = log.column("time"), fx = log.column("push_fx"), fy = log.column("push_fy");
  ASSERT_GE(fx, 0);
  for (int k = 0; k < 4; ++k) {
    const Push& p = scenario.pushes.pushes[static_cast<std::size_t>(k)];
    Vector3 integral = Vector3::Zero();
    for (int row = 0; row < log.numRows(); ++row) {
      const double t = log.at(row, time);
      if (t >= p.at - 1e-9 && t < p.at + 0.2) integral += 0.001 * Vector3(log.at(row, fx), log.at(row, fy), 0.0);
    }
    EXPECT_LT((integral - p.impulse).norm(), 0.011 * p.impulse.norm()) << "push " << k + 1;  // one period of 100
  }
  double largest = 0.0;
  for (const double x : m.push_largest_survived) largest = std::max(largest, x);
  EXPECT_NEAR(largest, scenario.pushes.pushes[3].impulse.norm(), 1e-12);  // the staircase's fourth step
}

// A push that knocks the robot down, then a small one: the second is not
// survived, reported as "down since push 1" without a slip (the simulation of
// a robot on the ground says nothing; H5's long runs diverged there, with
// slips of 1e28 m in events.csv).
TEST(PushScenario, PushesAfterAFallAreReportedDownSinceTheFall) {
  ScenarioOverrides overrides;
  overrides.scenario.push_back(parseOverrideAssignment(
      "scenario.pushes={frame: chest_link, duration: 0.1, judge: {window: 2.0, max_slip: 0.01, fall_height: 0.8}, "
      "list: [{at: 1, impulse: [25, 0, 0]}, {at: 3, impulse: [0.5, 0, 0]}, {at: 5, impulse: [0, 0.5, 0]}]}",
      "test"));
  const RunResult r = test::runShippedScenario("h5_pushes", 7.0, overrides);
  EXPECT_EQ(r.metrics.pushes_judged, 3);
  EXPECT_EQ(r.metrics.pushes_survived, 0);
  std::vector<std::string> pushes;
  for (const EventRecord& e : r.events)
    if (e.text.rfind("push ", 0) == 0) pushes.push_back(e.text);
  ASSERT_EQ(pushes.size(), 3u);
  EXPECT_NE(pushes[0].find("not survived: fell"), std::string::npos) << pushes[0];
  EXPECT_NE(pushes[0].find("(slip "), std::string::npos) << pushes[0];
  for (int k = 1; k < 3; ++k) {  // down for good: every later push, whatever the simulation reads
    EXPECT_NE(pushes[k].find("not survived: down since push 1"), std::string::npos) << pushes[k];
    EXPECT_EQ(pushes[k].find("slip"), std::string::npos) << pushes[k];
  }
}

// Issue 14's target on H5's controller (h5_controller.yaml: the bent-knee
// stance, LIP gains, angular-momentum damping, contact margins): a 4 N s push
// (the target) in each of the 8 directions, one every 2 s, each survived under
// `solver` (no fall, no failed step, no sole slip over 1 cm).
void expectTargetImpulseSurvivedInEveryDirection(const std::string& solver) {
  std::string list = "{frame: chest_link, duration: 0.1, judge: {window: 2.0, max_slip: 0.01, fall_height: 0.8}, list: [";
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 8; ++k) {
    char push[96];
    std::snprintf(push, sizeof push, "%s{at: %d, impulse: [%.6f, %.6f, 0]}", k > 0 ? ", " : "", 1 + 2 * k,
                  4.0 * std::cos(k * pi / 4.0), 4.0 * std::sin(k * pi / 4.0));
    list += push;
  }
  ScenarioOverrides overrides;
  overrides.scenario.push_back(parseOverrideAssignment("scenario.pushes=" + list + "]}", "test"));
  overrides.controller.push_back(parseOverrideAssignment("controller.solver.type=" + solver, "test"));
  const RunResult r = test::runShippedScenario("h5_pushes", 17.0, overrides);
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.pushes_judged, 8);
  EXPECT_EQ(m.pushes_survived, 8);
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  EXPECT_FALSE(m.fell);
  ASSERT_EQ(m.push_largest_survived.size(), 8u);
  for (int sector = 0; sector < 8; ++sector)  // the list prints 6 decimals: 4 N s to 2e-7
    EXPECT_NEAR(m.push_largest_survived[sector], 4.0, 1e-6) << "sector " << sector;
}

// tsid. H2(a)'s controller, which H5 used before, fails the lateral and
// backward ones (first failure at 2.84 N s alone, 1.98 N s in the staircase:
// docs/results.md, H5).
TEST(PushScenario, H5ControllerSurvivesTheTargetImpulseInEveryDirection) {
  expectTargetImpulseSurvivedInEveryDirection("tsid");
}

// weighted (from the nominal stance this list is survived also with the
// angular-momentum task at its former weight 1: what failed the 600-s run was
// the drift of the stance over many pushes, tested below).
TEST(PushScenario, H5ControllerSurvivesTheTargetImpulseInEveryDirectionUnderWeighted) {
  expectTargetImpulseSurvivedInEveryDirection("weighted");
}

// Under weighted the stance comes back between H5's pushes: just before each
// of the pushes 2-4 (and at the end) the posture and the CoM are back at
// their targets. With the angular-momentum task at weight 1 its damping held
// back the posture's return in the single QP (posture error 0.064, 0.119,
// 0.155, 0.157 rad there, CoM 1.9-3.4 mm, growing to 0.4-1.7 rad and 4 cm
// over the 600-s run, which fell at 4.32 N s); at 1e-2: 0.002-0.004 rad,
// 0.2 mm (docs/results.md, H5).
TEST(PushScenario, H5StanceComesBackBetweenPushesUnderWeighted) {
  ScenarioOverrides overrides;
  overrides.controller.push_back(parseOverrideAssignment("controller.solver.type=weighted", "test"));
  const RunResult r = test::runShippedScenario("h5_pushes", 9.0, overrides);
  EXPECT_EQ(r.metrics.pushes_survived, 4);
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  const LogTable log = LogTable::read(r.log_csv);
  const int time = log.column("time"), posture = log.column("err_posture"), com = log.column("err_com");
  ASSERT_GE(posture, 0);
  ASSERT_GE(com, 0);
  int checked = 0;
  for (int row = 0; row < log.numRows(); ++row) {
    const double t = log.at(row, time);
    if (t < 2.0 || std::abs(std::fmod(t, 2.0) - 0.999) > 1e-4) continue;  // 1 ms before t = 3, 5, 7, 9 s
    EXPECT_LT(log.at(row, posture), 0.02) << "t = " << t;
    EXPECT_LT(log.at(row, com), 1e-3) << "t = " << t;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

}  // namespace
}  // namespace hierarch::sandbox
