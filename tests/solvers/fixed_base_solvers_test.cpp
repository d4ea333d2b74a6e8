// Every hierarchy solver on the fixed-base KUKA configuration (no contact
// wrenches: empty wrench blocks everywhere) through the Controller. The tsid
// solver took maxCoeff() of an empty block there, an abort in builds with
// assertions (the sanitizer build of .ci/sanitize.sh keeps them on).
#include <gtest/gtest.h>

#include "hierarch/problem/controller.hpp"

namespace hierarch {
namespace {

TEST(FixedBaseSolvers, TheKukaConfigurationSolvesUnderEverySolver) {
  for (const char* solver : {"weighted", "hqp", "ghc", "tsid"}) {
    SCOPED_TRACE(solver);
    ControllerOverrides overrides;
    overrides.solver = solver;
    std::unique_ptr<Controller> c = Controller::fromFile(std::string(HIERARCH_CONFIGS_DIR) + "/kuka_lwr4.yaml", overrides);
    ASSERT_EQ(c->layout().numWrenches(), 0);
    const Command& command = c->update(c->initialState(), 0.0);
    EXPECT_EQ(command.status, SolveStatus::Optimal) << command.message;
    EXPECT_EQ(command.tau.size(), 7);
    EXPECT_TRUE(command.tau.allFinite());
    EXPECT_GT(command.tau.norm(), 1.0);  // gravity alone needs torque at the shoulder
  }
}

}  // namespace
}  // namespace hierarch
