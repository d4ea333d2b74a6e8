// Constraint::update() runs in the control loop: once setup() sized the rows,
// no constraint of the `constraints` plugin may touch the heap
// (tests/support/allocation_counter.cpp interposes the C allocator).
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hierarch/model.hpp"
#include "hierarch/problem/constraint.hpp"
#include "hierarch/registry/plugin_registry.hpp"
#include "support/allocation_counter.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

struct Built {
  std::string yaml;
  std::unique_ptr<Constraint> constraint;
};

std::unique_ptr<Constraint> make(const Model& model, const std::string& yaml) {
  const ConfigNode node = ConfigNode::loadString(yaml, "test.yaml");
  const std::string name = node.get<std::string>("name");
  auto c = PluginRegistry::global().createConstraint(node.get<std::string>("type"),
                                                     ConstraintSetup{model, node, name, 0.001});
  node.checkNoUnknownKeys();
  return c;
}

void checkModel(const std::string& model_name, const std::vector<std::string>& yamls) {
  const Model model = buildModelFromUrdfFile(test::projectModel(model_name));
  Data data(model);
  std::vector<Built> built;
  std::vector<ContactDeclaration> contacts;
  for (const std::string& y : yamls) {
    built.push_back({y, make(model, y)});
    for (const ContactDeclaration& d : built.back().constraint->declaredContacts()) contacts.push_back(d);
  }
  const VariableLayout layout(model, contacts);
  for (Built& b : built) b.constraint->setup(layout);

  std::mt19937 rng(7);
  RobotState state;
  state.q = randomConfiguration(model, rng);
  state.v = VectorX::Constant(model.nv, 0.4);
  computeControlQuantities(model, data, state);
  const ControlContext ctx{model, data, state, layout, 0.0, 0.001};
  for (Built& b : built) b.constraint->update(ctx);  // warm-up (the contact captures its reference)
  for (Built& b : built) {
    test::startCountingAllocations();
    b.constraint->update(ctx);
    b.constraint->update(ctx);
    EXPECT_EQ(test::stopCountingAllocations(), 0) << model_name << ": " << b.yaml;
    EXPECT_TRUE(b.constraint->equalityMatrix().allFinite());
  }
}

TEST(ConstraintNoAllocation, EveryConstraintUpdatesWithoutTouchingTheHeap) {
  checkModel("humanoid32", {
                               "name: eom\ntype: equation-of-motion\n",
                               "name: left\ntype: contact\nframe: l_sole\ncontact_type: planar\nkp: 10\nkd: 5\n",
                               "name: right\ntype: contact\nframe: r_sole\ncontact_type: planar\n",
                               "name: hand\ntype: contact\nframe: r_hand\ncontact_type: point\nkp: 10\nkd: 5\n",
                               "name: jl\ntype: joint-position-limits\nmargin: 0.01\n",
                               "name: vl\ntype: joint-velocity-limits\n",
                               "name: tl\ntype: torque-limits\nlimit: 30\n",
                               "name: near\ntype: obstacle-plane\nframe: l_hand\nnormal: [0, 0, 1]\noffset: -100\n"
                               "min_distance: 0\ninfluence_distance: 1000\ngain: 1\n",
                               "name: far\ntype: obstacle-plane\nframe: l_hand\nnormal: [0, 0, 1]\noffset: -100\n"
                               "min_distance: 0\ninfluence_distance: 1\ngain: 1\n",
                               "name: fc\ntype: friction-cone\ncontact: left\nmu: 0.5\nfacets: 6\nmin_normal_force: 1\n",
                               "name: cop\ntype: cop\ncontact: right\nx: [-0.05, 0.1]\ny: [-0.03, 0.03]\n",
                               "name: u\ntype: unilateral\ncontact: hand\n",
                           });
  checkModel("kuka_lwr4", {
                              "name: eom\ntype: equation-of-motion\n",
                              "name: tip\ntype: contact\nframe: lwr_ee\ncontact_type: point\nkp: 10\nkd: 5\n",
                              "name: jl\ntype: joint-position-limits\n",
                              "name: vl\ntype: joint-velocity-limits\nlimit: [1, 1, 1, 1, 1, 1, 1]\n",
                              "name: tl\ntype: torque-limits\n",
                              "name: wall\ntype: obstacle-plane\nframe: lwr_ee\nnormal: [1, 0, 0]\noffset: -10\n"
                              "influence_distance: 100\ngain: 2\n",
                              "name: fc\ntype: friction-cone\ncontact: tip\nmu: 0.5\n",
                              "name: u\ntype: unilateral\ncontact: tip\nmin_normal_force: 1\n",
                          });
}

// Constraint::setEnabled: a contact switched off pins its wrench to zero
// with the same rows (count and size), switched on again it writes the
// rigid-contact rows; switching and updating do not allocate. Other
// constraints refuse (false) and stay enabled.
TEST(ConstraintSetEnabled, ContactPinsItsWrenchWithTheSameRowsAndNoAllocation) {
  const Model model = buildModelFromUrdfFile(test::projectModel("kuka_lwr4"));
  Data data(model);
  const auto contact = make(model, "name: tip\ntype: contact\nframe: lwr_ee\ncontact_type: point\nkp: 10\nkd: 5\n");
  const auto limits = make(model, "name: tl\ntype: torque-limits\n");
  const auto cone = make(model, "name: fc\ntype: friction-cone\ncontact: tip\nmu: 0.5\nnormal: -z\n");
  const VariableLayout layout(model, contact->declaredContacts());
  contact->setup(layout);
  limits->setup(layout);
  cone->setup(layout);
  const int offset = layout.contacts()[0].offset;
  std::mt19937 rng(3);
  RobotState state;
  state.q = randomConfiguration(model, rng);
  state.v = VectorX::Constant(model.nv, 0.4);
  computeControlQuantities(model, data, state);
  const ControlContext ctx{model, data, state, layout, 0.0, 0.001};

  EXPECT_TRUE(contact->enabled());
  contact->update(ctx);
  const MatrixX rigid_A = contact->equalityMatrix();
  const VectorX rigid_b = contact->equalityVector();
  ASSERT_EQ(rigid_A.rows(), 3);
  EXPECT_GT(rigid_A.leftCols(model.nv).norm(), 0.1);
  EXPECT_EQ(rigid_A.middleCols(offset, 3).norm(), 0.0);

  test::startCountingAllocations();
  const bool switched = contact->setEnabled(false);
  contact->update(ctx);
  const long allocations_off = test::stopCountingAllocations();
  EXPECT_TRUE(switched);
  EXPECT_EQ(allocations_off, 0);
  EXPECT_FALSE(contact->enabled());
  ASSERT_EQ(contact->numEqualities(), 3);
  ASSERT_EQ(contact->equalityMatrix().cols(), rigid_A.cols());
  MatrixX pin = MatrixX::Zero(3, rigid_A.cols());
  pin.middleCols(offset, 3).setIdentity();
  EXPECT_EQ(contact->equalityMatrix(), pin);  // w = 0
  EXPECT_EQ(contact->equalityVector(), VectorX::Zero(3));

  test::startCountingAllocations();
  contact->setEnabled(true);
  contact->update(ctx);
  EXPECT_EQ(test::stopCountingAllocations(), 0);
  EXPECT_TRUE(contact->enabled());
  EXPECT_LE((contact->equalityMatrix() - rigid_A).norm(), 1e-12);
  EXPECT_LE((contact->equalityVector() - rigid_b).norm(), 1e-9);  // the reference is taken anew, same state

  EXPECT_FALSE(limits->setEnabled(false));
  EXPECT_TRUE(limits->enabled());
  // normal: -z flips the normal component of the cone's rows.
  EXPECT_GT(cone->inequalityMatrix()(0, offset + 2), 0.0);
}

// The "enabled: false" key starts a contact switched off.
TEST(ConstraintSetEnabled, ContactStartsDisabledFromYaml) {
  const Model model = buildModelFromUrdfFile(test::projectModel("kuka_lwr4"));
  const auto contact = make(model, "name: tip\ntype: contact\nframe: lwr_ee\ncontact_type: point\nenabled: false\n");
  EXPECT_FALSE(contact->enabled());
}

// The counter itself works: a vector that grows is seen.
TEST(ConstraintNoAllocation, CounterSeesAnAllocation) {
  test::startCountingAllocations();
  VectorX grown = VectorX::Zero(100);
  EXPECT_GE(test::stopCountingAllocations(), 1);
  EXPECT_EQ(grown.size(), 100);
}

}  // namespace
}  // namespace hierarch

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
