// The solver-agnostic stack (docs/config.md): `levels` at the top level, each
// solver's options in its own block, every block checked by its own solver,
// old-form files refused with a rewrite hint, what a solver cannot honour
// stated at set-up and its violations reported; every shipped controller
// configuration under every solver.
#include <gtest/gtest.h>

#include <filesystem>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

const std::string kTasks =
    "tasks:\n"
    "  - {name: ee, type: cartesian, frame: lwr_ee, target: [0.45, 0.15, 0.55], kp: 100, kd: 20}\n"
    "  - {name: elbow, type: cartesian, frame: lwr_elbow, target: [0.0, 0.1, 0.65], kp: 30, kd: 20}\n"
    "  - {name: posture, type: posture, kp: 30, kd: 20}\n";

std::string arm(const std::string& tail, const std::string& constraints = "  - {name: dynamics, type: equation-of-motion}\n") {
  return "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n"
         "initial_state: {joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}}\n" +
         kTasks + "constraints:\n" + constraints + tail;
}

std::string errorOf(const std::string& yaml, const ControllerOverrides& o = {}) {
  try {
    Controller::fromConfig(ConfigNode::loadString(yaml, "stack.yaml"), o);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::unique_ptr<Controller> build(const std::string& yaml, const ControllerOverrides& o = {}) {
  return Controller::fromConfig(ConfigNode::loadString(yaml, "stack.yaml"), o);
}

TEST(StackConfig, OldFormFilesGetARewriteHint) {
  std::string m = errorOf(arm("solver: {type: hqp, levels: [[ee], [elbow], [posture]]}\n"));
  EXPECT_NE(m.find("stack.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'levels': the hierarchy is named once for every solver, at the top level"), std::string::npos) << m;
  m = errorOf(arm("solver: {type: ghc, regularization: 1.0e-4}\n"));
  EXPECT_NE(m.find("key 'regularization': solver options go into a block named after the solver, e.g. "
                   "`solver: {type: ghc, ghc: {regularization: ...}}`"),
            std::string::npos)
      << m;
}

TEST(StackConfig, BlocksAreNamedAfterKnownSolversAndCheckedByThem) {
  std::string m = errorOf(arm("solver: {type: hqp, hpq: {rank_tolerance: 1.0e-7}}\n"));
  EXPECT_NE(m.find("unknown solver block 'hpq' (did you mean 'hqp'?)"), std::string::npos) << m;
  // A block the run does not use is checked all the same, by its solver.
  m = errorOf(arm("solver: {type: weighted, hqp: {rank_tolerence: 1.0e-7}}\n"));
  EXPECT_NE(m.find("solver: hqp: unknown key 'rank_tolerence' (did you mean 'rank_tolerance'?)"), std::string::npos) << m;
  m = errorOf(arm("solver: {type: weighted, ghc: {regularization: -1}}\n"));
  EXPECT_NE(m.find("solver: ghc: key 'regularization': must be positive"), std::string::npos) << m;
  m = errorOf(arm("solver: {type: weighted, tsid: {force_distribution: mmentum}}\n"));
  EXPECT_NE(m.find("key 'force_distribution': unknown value 'mmentum'"), std::string::npos) << m;
  // The options of the selected solver come from its block only.
  auto c = build(arm("levels: [[ee], [elbow], [posture]]\nsolver: {type: hqp, ghc: {regularization: 0.5}}\n"));
  EXPECT_STREQ(c->solver().type(), "hqp");
}

TEST(StackConfig, LevelsAreCheckedAgainstTheTasks) {
  std::string m = errorOf("levels: [[ef], [elbow, posture]]\n" + arm("solver: {type: hqp}\n"));
  EXPECT_NE(m.find("stack.yaml:1: key 'levels': unknown task 'ef' (did you mean 'ee'?); known tasks: ee, elbow, posture"),
            std::string::npos)
      << m;
  m = errorOf("levels: [[ee], [elbow]]\n" + arm("solver: {type: hqp}\n"));
  EXPECT_NE(m.find("task 'posture' is in no level"), std::string::npos) << m;
  m = errorOf("levels: {ee: 1}\n" + arm("solver: {type: hqp}\n"));
  EXPECT_NE(m.find("key 'levels': expected a list of levels"), std::string::npos) << m;
  auto c = build("levels: [ee, [elbow, posture]]\n" + arm("solver: {type: hqp}\n"));
  ASSERT_EQ(c->priorities().numLevels(), 2);
  EXPECT_EQ(c->levels()[1], (std::vector<std::string>{"elbow", "posture"}));
}

TEST(StackConfig, AMistypedOverrideIsBlamedOnTheOverrideNotOnTheFile) {
  const std::string m = errorOf(arm("solver: {type: hqp}\n"), {"ghq", ""});
  EXPECT_EQ(m.rfind("--solver: unknown solver type 'ghq' (did you mean 'ghc'?); known types: ", 0), 0u) << m;
  EXPECT_EQ(m.find("stack.yaml"), std::string::npos) << m;
  const std::string q = errorOf(arm("solver: {type: hqp}\n"), {"", "active-sat"});
  EXPECT_EQ(q.rfind("--qp: unknown QP backend type 'active-sat' (did you mean 'active-set'?)", 0), 0u) << q;
}

TEST(StackConfig, EachSolverStatesWhatItDoesNotHonour) {
  const std::string limits =
      "  - {name: dynamics, type: equation-of-motion}\n"
      "  - {name: speeds, type: joint-velocity-limits, limit: 1.0}\n"
      "  - {name: torques, type: torque-limits, limit: 0.5}\n";
  const std::string tail = "levels: [[ee], [elbow], [posture]]\nsolver: {type: hqp}\n";
  EXPECT_TRUE(build(arm(tail, limits))->warnings().empty());
  EXPECT_TRUE(build(arm(tail, limits), {"ghc", ""})->warnings().empty());
  const auto tsid = build(arm(tail, limits), {"tsid", ""});
  ASSERT_EQ(tsid->warnings().size(), 1u);
  EXPECT_NE(tsid->warnings()[0].find("tsid enforces no inequality: the limits of 'speeds', 'torques' are checked, not enforced"),
            std::string::npos)
      << tsid->warnings()[0];
  const auto weighted = build(arm(tail, limits), {"weighted", ""});
  ASSERT_EQ(weighted->warnings().size(), 1u);
  EXPECT_NE(weighted->warnings()[0].find("weighted has no strict levels"), std::string::npos);
  // Without `levels` the weighted solver has nothing to leave out.
  EXPECT_TRUE(build(arm("solver: {type: weighted}\n", limits))->warnings().empty());
  const auto qs = build(arm(tail, limits), {"ghc-quasistatic", ""});
  ASSERT_EQ(qs->warnings().size(), 1u);
  EXPECT_NE(qs->warnings()[0].find("acceleration-level constraints 'speeds'"), std::string::npos) << qs->warnings()[0];
}

TEST(StackConfig, AViolatedLimitThatTheSolverIgnoresIsReportedNotOptimal) {
  const std::string limits =
      "  - {name: dynamics, type: equation-of-motion}\n"
      "  - {name: torques, type: torque-limits, limit: 0.5}\n";
  RobotState s;
  // hqp enforces |tau| <= 0.5; tsid returns its unconstrained torques and says so.
  auto hqp = build(arm("levels: [[ee], [elbow], [posture]]\nsolver: {type: hqp}\n", limits));
  s = hqp->initialState();
  const Command& h = hqp->update(s, 0.0);
  ASSERT_EQ(h.status, SolveStatus::Optimal) << h.message;
  EXPECT_LE(h.tau.cwiseAbs().maxCoeff(), 0.5 + 1e-9);
  auto tsid = build(arm("levels: [[ee], [elbow], [posture]]\nsolver: {type: tsid}\n", limits));
  const Command& t = tsid->update(s, 0.0);
  EXPECT_EQ(t.status, SolveStatus::LimitViolated);
  EXPECT_TRUE(isSolved(t.status));
  EXPECT_GT(t.tau.cwiseAbs().maxCoeff(), 0.5 + 1e-3);  // the solver's torques, not the fallback's
  EXPECT_NE(t.message.find("constraint 'torques' (type 'torque-limits', not enforced by solver 'tsid') is violated at row"),
            std::string::npos)
      << t.message;
  // The same problem within the limit: optimal.
  auto loose = build(arm("levels: [[ee], [elbow], [posture]]\nsolver: {type: tsid}\n",
                         "  - {name: dynamics, type: equation-of-motion}\n  - {name: torques, type: torque-limits, limit: 1.0e4}\n"));
  EXPECT_EQ(loose->update(s, 0.0).status, SolveStatus::Optimal);
}

// Two compatible tasks (the end effector's position and the elbow's height:
// 4 rows on 7 joints; the elbow's own position has 2 DoF) share the top level:
// one least-squares block under every strict solver, so GHC's top level is
// as exact as HQP's (it was two independent, summed solutions before).
TEST(StackConfig, TasksSharingALevelAreOneLeastSquaresBlockUnderGhcAsUnderHqp) {
  std::string yaml = "levels: [[ee, elbow], [posture]]\n" + arm("solver: {type: hqp, ghc: {regularization: 1.0e-9}, hqp: {singular_damping: 0}}\n");
  yaml.replace(yaml.find("kp: 30, kd: 20}"), 15, "kp: 30, kd: 20, selection: [0, 0, 1]}");
  auto hqp = build(yaml);
  auto ghc = build(yaml, {"ghc", ""});
  const RobotState s = hqp->initialState();
  const Command& h = hqp->update(s, 0.0);
  const Command& g = ghc->update(s, 0.0);
  ASSERT_EQ(h.status, SolveStatus::Optimal) << h.message;
  ASSERT_EQ(g.status, SolveStatus::Optimal) << g.message;
  const double scale = ghc->task("ee").vector().norm() + ghc->task("elbow").vector().norm();
  ASSERT_GT(scale, 1.0);  // the tasks ask for real accelerations
  for (int k : {0, 1}) {
    EXPECT_LT(h.tasks[k].residual, 1e-9 * scale) << h.tasks[k].name;
    // (two summed, independent solutions left residuals of the order of the tasks' own: 3.15 and 6.4 m/s^2)
    EXPECT_LT(g.tasks[k].residual, 1e-5 * scale) << g.tasks[k].name;
  }
  // The posture is projected into the whole level, so it cannot disturb it.
  EXPECT_LT(std::abs(g.tasks[2].residual - h.tasks[2].residual), 1e-3 * (1.0 + h.tasks[2].residual));
}

// Every shipped controller configuration runs under every solver (the
// configurations' own solver blocks, the others' defaults): no unknown key,
// no configuration error, a solved first step.
TEST(StackConfig, EveryShippedConfigurationRunsUnderEverySolver) {
  const std::filesystem::path root = std::filesystem::path(test::projectModel("kuka_lwr4")).parent_path().parent_path();
  std::vector<std::string> files;
  for (const char* dir : {"configs", "scenarios", "scenarios/icub", "scenarios/iiwa14"})
    for (const auto& entry : std::filesystem::directory_iterator(root / dir)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() == ".yaml" && (std::string(dir) == "configs" || name.find("controller") != std::string::npos))
        files.push_back(entry.path().string());
    }
  ASSERT_GE(files.size(), 20u);
  int runs = 0;
  for (const std::string& f : files) {
    if ((f.find("/icub/") != std::string::npos || f.find("/iiwa14/") != std::string::npos) && !test::sharedModelsPresent())
      continue;
    for (const char* solver : {"weighted", "hqp", "ghc", "ghc-quasistatic", "tsid"}) {
      std::unique_ptr<Controller> c;
      try {
        c = Controller::fromFile(f, {solver, ""});
      } catch (const std::exception& e) {
        ADD_FAILURE() << f << " --solver " << solver << ": " << e.what();
        continue;
      }
      const Command& cmd = c->update(c->initialState(), 0.0);
      // kuka_lwr4_infeasible.yaml is infeasible on purpose: every solver that
      // enforces its rows must name the cause and solve it relaxed.
      const bool infeasible = f.find("_infeasible.yaml") != std::string::npos;
      if (infeasible && cmd.status != SolveStatus::LimitViolated) {
        EXPECT_EQ(cmd.status, SolveStatus::Relaxed) << f << " --solver " << solver << ": " << cmd.message;
      } else {
        EXPECT_TRUE(isSolved(cmd.status)) << f << " --solver " << solver << ": " << toString(cmd.status) << ": "
                                          << cmd.message;
      }
      ++runs;
    }
  }
  EXPECT_GE(runs, 5 * 16);
}

}  // namespace
}  // namespace hierarch
