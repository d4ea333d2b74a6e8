// The Controller's run-time hierarchy (docs/config.md, "Run-time hierarchy"):
// what each solver does with setHierarchy, deleteTask, insertTask, rampWeight,
// rampTarget and setPriority, read back through levels(), priority() and the
// tasks' weights, and the errors of bad calls.
#include <gtest/gtest.h>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

std::unique_ptr<Controller> arm(const std::string& solver, const std::string& extra = "",
                                const std::string& constraints = "") {
  const std::string yaml =
      "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n"
      "initial_state: {joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}}\n"
      "tasks:\n"
      "  - {name: ee, type: cartesian, frame: lwr_ee, target: [0.45, 0.15, 0.55], kp: 100, kd: 20, weight: 1}\n"
      "  - {name: elbow, type: cartesian, frame: lwr_elbow, target: [0.0, 0.1, 0.65], kp: 30, kd: 20, weight: 0.5}\n"
      "  - {name: posture, type: posture, kp: 30, kd: 20, weight: 1.0e-3}\n"
      "constraints:\n  - {name: dynamics, type: equation-of-motion}\n" + constraints +
      "levels: [[elbow], [ee], [posture]]\n"
      "solver: {type: " + solver + "}\n" + extra;
  return Controller::fromConfig(ConfigNode::loadString(yaml, "arm.yaml"));
}

const Command& step(Controller& c, double t) { return c.update(c.initialState(), t); }

/// The decision vector x = (qdd, tau, w) of a command.
VectorX solutionOf(const Controller& c, const Command& cmd) {
  const VariableLayout& layout = c.layout();
  VectorX x = VectorX::Zero(layout.size());
  x.segment(layout.qddOffset(), layout.nv()) = cmd.qdd;
  x.segment(layout.tauOffset(), layout.numActuated()) = cmd.tau;
  x.segment(layout.wrenchOffset(), layout.numWrenches()) = cmd.wrenches;
  return x;
}

TEST(ControllerHierarchy, GhcRearrangesByCosineAlphasAndReadsThemBack) {
  auto c = arm("ghc");
  const int ee = c->taskIndex("ee"), elbow = c->taskIndex("elbow");
  step(*c, 0.0);
  EXPECT_EQ(c->priority(ee, elbow), 1.0);  // the elbow is above the end effector
  EXPECT_EQ(c->priority(elbow, ee), 0.0);
  c->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 1.0, 1.0);
  EXPECT_EQ(c->levels(), (Levels{{"ee"}, {"elbow"}, {"posture"}}));
  step(*c, 1.25);
  EXPECT_NEAR(c->priority(ee, elbow), 1.0 - (0.5 - 0.5 * std::cos(0.25 * M_PI)), 1e-12);
  EXPECT_NEAR(c->priority(elbow, ee) + c->priority(ee, elbow), 1.0, 1e-12);  // a swap keeps alpha_ji = 1 - alpha_ij
  EXPECT_NEAR(c->priorityTarget(elbow, ee), 1.0, 0.0);
  const Command& end = step(*c, 2.0);
  EXPECT_EQ(c->priority(elbow, ee), 1.0);
  EXPECT_EQ(c->priority(ee, elbow), 0.0);
  EXPECT_EQ(end.tasks[ee].level, 0);
  EXPECT_EQ(c->lastPriorityChange(ee), 2.0);
}

TEST(ControllerHierarchy, GhcDeletesAndInsertsATaskThroughItsOwnAlpha) {
  auto c = arm("ghc");
  const int ee = c->taskIndex("ee"), elbow = c->taskIndex("elbow"), posture = c->taskIndex("posture");
  const double before = step(*c, 0.0).tasks[elbow].residual;
  c->deleteTask("elbow", 0.1, 0.2);
  step(*c, 0.2);
  EXPECT_NEAR(c->priority(elbow, elbow), 0.5, 1e-12);
  EXPECT_FALSE(c->isDeleted("elbow"));  // still fading out
  const Command& gone = step(*c, 0.3);
  EXPECT_EQ(c->priority(elbow, elbow), 1.0);
  EXPECT_EQ(c->priority(ee, elbow), 0.0);       // nobody is projected into a deleted task
  EXPECT_EQ(c->priority(posture, elbow), 0.0);
  EXPECT_TRUE(c->isDeleted("elbow"));
  EXPECT_GT(gone.tasks[elbow].residual, before + 1e-3);  // it no longer acts
  c->insertTask("elbow", 0.4, 0.2);
  const Command& back = step(*c, 0.6);
  EXPECT_EQ(c->priority(elbow, elbow), 0.0);
  EXPECT_EQ(c->priority(ee, elbow), 1.0);
  EXPECT_NEAR(back.tasks[elbow].residual, before, 1e-9 * (1.0 + before));
}

TEST(ControllerHierarchy, WeightedRampsTheWeightsOfDeletedAndInsertedTasks) {
  auto c = arm("weighted");
  c->deleteTask("elbow", 0.0, 1.0);
  step(*c, 0.5);
  EXPECT_NEAR(c->task("elbow").weight(), 0.25, 1e-12);  // 0.5 (1 - s(0.5)), s = 0.5
  step(*c, 1.0);
  EXPECT_EQ(c->task("elbow").weight(), 0.0);
  EXPECT_TRUE(c->isDeleted("elbow"));
  c->insertTask("elbow", 1.0, 1.0);
  step(*c, 2.0);
  EXPECT_EQ(c->task("elbow").weight(), 0.5);
  c->rampWeight("posture", 1.0, 2.0, 2.0);
  step(*c, 3.0);
  EXPECT_NEAR(c->task("posture").weight(), 1e-3 + 0.5 * (1.0 - 1e-3), 1e-12);
  EXPECT_TRUE(std::isnan(c->priority(0, 1)));  // no alphas
}

TEST(ControllerHierarchy, InstantHqpSwitchesLevelsAtOnceAndDeletesAtTheEndOfTheDuration) {
  auto c = arm("hqp", "level_switches: instant\n");
  c->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 0.0, 1.0);
  const Command& now = step(*c, 0.0);
  EXPECT_EQ(now.tasks[c->taskIndex("ee")].level, 0);
  EXPECT_LT(now.tasks[c->taskIndex("ee")].residual, 1e-8);
  c->deleteTask("elbow", 0.0, 0.5);
  step(*c, 0.4);
  EXPECT_EQ(c->task("elbow").weight(), 0.5);
  EXPECT_FALSE(c->isDeleted(c->taskIndex("elbow")));
  step(*c, 0.5);
  EXPECT_EQ(c->task("elbow").weight(), 0.0);
  EXPECT_TRUE(c->isDeleted(c->taskIndex("elbow")));
  c->insertTask("elbow", 0.6, 0.1);
  step(*c, 0.65);
  EXPECT_EQ(c->task("elbow").weight(), 0.0);
  step(*c, 0.7);
  EXPECT_EQ(c->task("elbow").weight(), 0.5);
}

// Blended level switches (the default for hqp and tsid): over the duration
// the command is (1 - s) x_before + s x_after, each the strict solution of its
// hierarchy, s the cosine progress; then the new hierarchy's alone. The
// references are controllers that switch at once (level_switches: instant).
void expectBlendOf(const Command& blended, const Command& before, const Command& after, double s) {
  const VectorX qdd = (1.0 - s) * before.qdd + s * after.qdd;
  const VectorX tau = (1.0 - s) * before.tau + s * after.tau;
  EXPECT_LE((blended.qdd - qdd).norm(), 1e-8 * (1.0 + qdd.norm()));
  EXPECT_LE((blended.tau - tau).norm(), 1e-8 * (1.0 + tau.norm()));
  EXPECT_GT((before.qdd - after.qdd).norm(), 1.0);  // the two hierarchies do differ
}

TEST(ControllerHierarchy, HqpAndTsidBlendALevelSwitchBetweenTheTwoStrictSolutions) {
  for (const char* solver : {"hqp", "tsid"}) {
    SCOPED_TRACE(solver);
    auto c = arm(solver), before = arm(solver, "level_switches: instant\n"), after = arm(solver, "level_switches: instant\n");
    step(*c, 0.0);
    after->setHierarchy({{"posture"}, {"ee"}, {"elbow"}}, 0.0, 0.0);
    c->setHierarchy({{"posture"}, {"ee"}, {"elbow"}}, 1.0, 1.0);
    EXPECT_EQ(c->levels(), (Levels{{"posture"}, {"ee"}, {"elbow"}}));
    for (const double t : {1.0, 1.25, 1.5, 1.9}) {
      SCOPED_TRACE(t);
      const Command& cmd = step(*c, t);
      ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
      expectBlendOf(cmd, step(*before, t), step(*after, t), 0.5 - 0.5 * std::cos(M_PI * (t - 1.0)));
    }
    const Command& end = step(*c, 2.0);
    EXPECT_LE((end.qdd - step(*after, 2.0).qdd).norm(), 1e-8 * (1.0 + end.qdd.norm()));
    EXPECT_LT(end.tasks[c->taskIndex("posture")].residual, 1e-8);  // the new top level, exact again
  }
}

// level_switches: references. Without an active bound every level's
// solution is linear in its b, and the tasks' values determine x (the posture
// has full rank), so the new hierarchy solved for (1 - s) A x_old + s b is the
// blend (1 - s) x_old + s x_new: the two modes agree, from the old hierarchy's
// command at the switch to the new one's at its end.
TEST(ControllerHierarchy, SteeredReferencesAgreeWithTheBlendWithoutActiveBounds) {
  for (const char* solver : {"hqp", "tsid"}) {
    SCOPED_TRACE(solver);
    auto c = arm(solver, "level_switches: references\n"), blend = arm(solver);
    auto before = arm(solver, "level_switches: instant\n"), after = arm(solver, "level_switches: instant\n");
    step(*c, 0.0);
    step(*blend, 0.0);
    after->setHierarchy({{"ee"}, {"posture"}, {"elbow"}}, 0.0, 0.0);
    c->setHierarchy({{"ee"}, {"posture"}, {"elbow"}}, 1.0, 1.0);
    blend->setHierarchy({{"ee"}, {"posture"}, {"elbow"}}, 1.0, 1.0);
    const VectorX first = step(*c, 1.0).qdd;
    EXPECT_LE((first - step(*before, 1.0).qdd).norm(), 1e-8 * (1.0 + first.norm()));
    for (const double t : {1.25, 1.5, 1.9}) {
      const Command& cmd = step(*c, t);
      ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
      EXPECT_LE((cmd.qdd - step(*blend, t).qdd).norm(), 1e-8 * (1.0 + cmd.qdd.norm())) << t;
      const int posture = c->taskIndex("posture");  // residuals of the tasks' own references
      EXPECT_NEAR(cmd.tasks[posture].residual,
                  (c->task("posture").matrix() * solutionOf(*c, cmd) - c->task("posture").vector()).norm(), 1e-12);
    }
    const Command& end = step(*c, 2.0);
    EXPECT_LE((end.qdd - step(*after, 2.0).qdd).norm(), 1e-8 * (1.0 + end.qdd.norm()));
  }
}

// Under an active torque bound they differ: the blend mixes in the new
// hierarchy's solution for the tasks' own b from the first step, the steered
// references ask the new top level (ee) at first only what the old hierarchy
// gave it. The top level then meets its steered reference exactly when the
// bound lets it; the bounds hold throughout and the end is the new hierarchy's.
TEST(ControllerHierarchy, SteeredReferencesUnderAnActiveBound) {
  const std::string limits = "  - {name: torques, type: torque-limits, limit: 3}\n";
  auto c = arm("hqp", "level_switches: references\n", limits), blend = arm("hqp", "", limits);
  auto before = arm("hqp", "level_switches: instant\n", limits), after = arm("hqp", "level_switches: instant\n", limits);
  after->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 0.0, 0.0);
  step(*c, 0.0);
  step(*blend, 0.0);
  c->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 0.0, 1.0);
  blend->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 0.0, 1.0);
  double largest_difference = 0.0;
  for (const double t : {0.1, 0.5, 0.9}) {
    SCOPED_TRACE(t);
    const Command& cmd = step(*c, t);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    EXPECT_LE(cmd.tau.cwiseAbs().maxCoeff(), 3.0 + 1e-9);
    const VectorX x = solutionOf(*c, cmd), old_x = solutionOf(*before, step(*before, t));
    const double s = 0.5 - 0.5 * std::cos(M_PI * t);
    const Task& ee = c->task("ee");
    const VectorX steered = (1.0 - s) * (ee.matrix() * old_x) + s * ee.vector();
    std::printf("[ t = %.1f ] ee: |A x - b(s)| %.3g, |A x - b| %.3g\n", t, (ee.matrix() * x - steered).norm(),
                (ee.matrix() * x - ee.vector()).norm());
    // Measured: 0.611 against 157 at t = 0.1 (the bound binds it more as s grows).
    if (t == 0.1) EXPECT_LT((ee.matrix() * x - steered).norm(), 0.05 * (ee.matrix() * x - ee.vector()).norm());
    largest_difference = std::max(largest_difference, (cmd.qdd - step(*blend, t).qdd).norm());
  }
  EXPECT_GT(largest_difference, 1e-3);
  const Command& end = step(*c, 1.0);
  EXPECT_LE((end.qdd - step(*after, 1.0).qdd).norm(), 1e-8 * (1.0 + end.qdd.norm()));
}

TEST(ControllerHierarchy, HqpBlendsADeletionAndAnInsertion) {
  auto c = arm("hqp"), with = arm("hqp", "level_switches: instant\n"), without = arm("hqp", "level_switches: instant\n");
  without->deleteTask("elbow", 0.0, 0.0);
  step(*c, 0.0);
  c->deleteTask("elbow", 0.0, 0.5);
  expectBlendOf(step(*c, 0.2), step(*with, 0.2), step(*without, 0.2), 0.5 - 0.5 * std::cos(M_PI * 0.4));
  EXPECT_FALSE(c->isDeleted("elbow"));
  const Command& gone = step(*c, 0.5);
  EXPECT_TRUE(c->isDeleted("elbow"));
  EXPECT_LE((gone.qdd - step(*without, 0.5).qdd).norm(), 1e-8 * (1.0 + gone.qdd.norm()));
  c->insertTask("elbow", 0.6, 0.2);
  EXPECT_FALSE(c->isDeleted("elbow"));
  EXPECT_EQ(c->task("elbow").weight(), 0.5);  // at its weight in the new hierarchy from the start
  expectBlendOf(step(*c, 0.65), step(*without, 0.65), step(*with, 0.65), 0.5 - 0.5 * std::cos(M_PI * 0.25));
  const Command& back = step(*c, 0.8);
  EXPECT_LE((back.qdd - step(*with, 0.8).qdd).norm(), 1e-8 * (1.0 + back.qdd.norm()));
}

// K3's 1▷3: a new hierarchy and a deletion at the same instant blend from the
// hierarchy before both, not from the first change's result.
TEST(ControllerHierarchy, ChangesAtTheSameInstantShareOneBlend) {
  auto c = arm("hqp"), before = arm("hqp", "level_switches: instant\n"), after = arm("hqp", "level_switches: instant\n");
  after->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 0.0, 0.0);
  after->deleteTask("elbow", 0.0, 0.0);
  step(*c, 0.0);
  c->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 1.0, 1.0);
  c->deleteTask("elbow", 1.0, 1.0);
  expectBlendOf(step(*c, 1.5), step(*before, 1.5), step(*after, 1.5), 0.5);
}

// Under active torque bounds the blend stays within them: the rows are
// linear in (qdd, tau, w), so a convex combination of two feasible solutions
// is feasible.
TEST(ControllerHierarchy, BlendedSwitchKeepsActiveBounds) {
  const std::string limits = "  - {name: torques, type: torque-limits, limit: 3}\n";
  auto c = arm("hqp", "", limits), after = arm("hqp", "level_switches: instant\n", limits);
  after->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 0.0, 0.0);
  const double t_before = step(*c, 0.0).tau.cwiseAbs().maxCoeff(), t_after = step(*after, 0.0).tau.cwiseAbs().maxCoeff();
  EXPECT_NEAR(t_before, 3.0, 1e-9);  // a bound is active in both hierarchies
  EXPECT_NEAR(t_after, 3.0, 1e-9);
  c->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 0.0, 1.0);
  for (const double t : {0.1, 0.5, 0.9}) {
    const Command& cmd = step(*c, t);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    EXPECT_LE(cmd.tau.cwiseAbs().maxCoeff(), 3.0 + 1e-9) << t;
  }
}

// A solver of the user's that fills SolverOutput::task_objectives (sized by
// the controller, NaN on entry): the outgoing instance of a blend gets the
// same contract. It reports each task's index as its objective and the
// command's objective residuals are then the tasks' residuals at the blend.
class ObjectiveWritingSolver final : public HierarchySolver {
 public:
  explicit ObjectiveWritingSolver(const SolverSetup& setup) : n_(setup.layout.size()) {}
  const char* type() const override { return "objective-writer"; }
  void configure(const std::vector<Task*>&, const Priorities&, const std::vector<Constraint*>&) override {}
  void solve(const ControlContext&, const std::vector<Task*>& tasks, const std::vector<Constraint*>&,
             SolverOutput& out) override {
    ASSERT_EQ(out.task_objectives.size(), static_cast<int>(tasks.size()));
    ASSERT_TRUE(std::isnan(out.task_objectives[0]));
    for (int k = 0; k < out.task_objectives.size(); ++k) out.task_objectives[k] = k;
    out.x = VectorX::Zero(n_);
    out.status = SolveStatus::Optimal;
  }

 private:
  int n_;
};

TEST(ControllerHierarchy, TheOutgoingSolverOfABlendGetsTheOutputContract) {
  PluginRegistry::global().addSolver("objective-writer", [](const SolverSetup& setup) {
    return std::unique_ptr<HierarchySolver>(new ObjectiveWritingSolver(setup));
  });
  auto c = arm("objective-writer");
  step(*c, 0.0);
  c->setHierarchy({{"ee"}, {"elbow"}, {"posture"}}, 0.0, 1.0);
  const Command& cmd = step(*c, 0.5);
  ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
  for (const TaskReport& r : cmd.tasks) EXPECT_EQ(r.objective_residual, r.residual) << r.name;
}

TEST(ControllerHierarchy, LevelSwitchesOptionIsChecked) {
  try {
    arm("hqp", "level_switches: smooth\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("level_switches"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'blend', 'references' or 'instant'"), std::string::npos) << e.what();
  }
}

TEST(ControllerHierarchy, TargetsRampAlongTheCosineProfile) {
  auto c = arm("hqp");
  step(*c, 0.0);
  const VectorX from = c->task("ee").target();
  VectorX to(3);
  to << 0.3, 0.0, 0.6;
  c->rampTarget("ee", to, 1.0, 2.0);
  step(*c, 0.5);
  EXPECT_TRUE(c->task("ee").target().isApprox(from));
  step(*c, 2.0);
  EXPECT_TRUE(c->task("ee").target().isApprox(0.5 * (from + to), 1e-12));
  step(*c, 3.5);
  EXPECT_TRUE(c->task("ee").target().isApprox(to, 1e-15));
}

TEST(ControllerHierarchy, InsertingANewTaskFromItsYaml) {
  for (const char* solver : {"ghc", "hqp", "weighted"}) {
    auto c = arm(solver);
    step(*c, 0.0);
    c->insertTask(ConfigNode::loadString("{name: wrist, type: cartesian, frame: lwr_ee, mode: orientation, kp: 10}", "new.yaml"),
                  1, 0.0, 0.5);
    ASSERT_EQ(c->numTasks(), 4) << solver;
    EXPECT_EQ(c->levels()[1], (std::vector<std::string>{"ee", "wrist"})) << solver;
    const Command& cmd = step(*c, 1.0);
    EXPECT_EQ(cmd.status, SolveStatus::Optimal) << solver << ": " << cmd.message;
    EXPECT_EQ(cmd.tasks.size(), 4u);
    EXPECT_FALSE(c->isDeleted("wrist")) << solver;
  }
}

TEST(ControllerHierarchy, BadCallsNameWhatIsWrong) {
  auto c = arm("ghc");
  auto message = [&](auto&& call) {
    try {
      call();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([&] { c->setHierarchy({{"ee"}, {"elbw"}, {"posture"}}, 0, 1); }).find("no task 'elbw' (did you mean 'elbow'?)"),
            std::string::npos);
  EXPECT_NE(message([&] { c->setHierarchy({{"ee"}, {"elbow"}}, 0, 1); }).find("task 'posture' is in no level"), std::string::npos);
  EXPECT_NE(message([&] { c->rampWeight("ee", -1.0, 0, 1); }).find("the weight must be finite and >= 0"), std::string::npos);
  EXPECT_NE(message([&] { c->setTaskWeight("ee", std::nan("")); }).find("the weight must be finite"), std::string::npos);
  EXPECT_NE(message([&] { c->rampTarget("ee", VectorX::Zero(2), 0, 1); }).find("takes a target of 3 numbers, got 2"),
            std::string::npos);
  EXPECT_NE(message([&] { c->deleteTask("ee", 0, -1); }).find("the duration must be finite and >= 0"), std::string::npos);
  EXPECT_NE(message([&] { c->setPriority("ee", "elbow", 1.5, 0, 1); }).find("alpha must be in [0, 1]"), std::string::npos);
  auto hqp = arm("hqp");
  EXPECT_FALSE(hqp->setPriority("ee", "elbow", 1.0, 0.0, 1.0));  // no alphas: said, nothing changes
}

}  // namespace
}  // namespace hierarch

namespace hierarch {
namespace {

// A motion task's integral holds while the hierarchy around it changes
// (Task::setHierarchyChanging): deleted, then inserted at 0.05 s over 0.05 s,
// the elbow (ki 10) integrates from 0.10 s; with `integral_in_transitions:
// keep` from the insertion call at 0.05 s. At a constant state (constant
// error e) their task accelerations then differ by ki e (0.10 - 0.05).
TEST(ControllerHierarchy, IntegralsHoldWhileTheHierarchyAroundTheTaskChanges) {
  for (const char* solver : {"ghc", "hqp"}) {
    auto build = [&](const std::string& mode) {
      const std::string yaml =
          "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n"
          "initial_state: {joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}}\n"
          "tasks:\n"
          "  - {name: ee, type: cartesian, frame: lwr_ee, target: [0.45, 0.15, 0.55], kp: 100, kd: 20}\n"
          "  - {name: elbow, type: cartesian, frame: lwr_elbow, target: [0.0, 0.1, 0.65], kp: 30, kd: 20, ki: 10, "
          "integral_in_transitions: " + mode + "}\n"
          "  - {name: posture, type: posture, kp: 30, kd: 20}\n"
          "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
          "levels: [[elbow], [ee], [posture]]\n"
          "solver: {type: " + std::string(solver) + "}\n";
      return Controller::fromConfig(ConfigNode::loadString(yaml, "arm.yaml"));
    };
    auto hold = build("hold"), keep = build("keep");
    const int elbow = hold->taskIndex("elbow");
    for (Controller* c : {hold.get(), keep.get()}) {
      c->deleteTask("elbow", 0.0, 0.0);
      for (int k = 0; k <= 200; ++k) {
        const double t = 0.001 * k;
        if (k == 50) c->insertTask("elbow", t, 0.05);
        step(*c, t);
        const bool held = dynamic_cast<const MotionTask&>(c->task(elbow)).integralHeld();
        if (c == hold.get() && k == 70) EXPECT_TRUE(held) << solver << ": inserting";
        if (c == hold.get() && k == 20) EXPECT_TRUE(held) << solver << ": deleted";
        if (k == 150) EXPECT_EQ(held, false) << solver;
      }
    }
    const VectorX e = hold->task(elbow).error();
    ASSERT_GT(e.norm(), 0.05);
    const VectorX difference = keep->task(elbow).vector() - hold->task(elbow).vector();
    EXPECT_LT((difference - 10.0 * e * 0.05).cwiseAbs().maxCoeff(), 10.0 * e.cwiseAbs().maxCoeff() * 0.0021)
        << solver << ": " << difference.transpose() << " against " << (0.5 * e).transpose();
  }
  EXPECT_THROW(Controller::fromConfig(ConfigNode::loadString(
                   "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n"
                   "tasks: [{name: p, type: posture, integral_in_transitions: sometimes}]\n"
                   "solver: {type: ghc}\n", "bad.yaml")),
               ConfigError);
}

}  // namespace
}  // namespace hierarch
