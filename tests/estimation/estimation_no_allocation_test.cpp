// After set-up, ContactWrenchEstimator::estimate does not touch the heap.
#include <gtest/gtest.h>

#include <random>

#include "estimation/humanoid_sensors.hpp"
#include "hierarch/estimation.hpp"
#include "hierarch/model.hpp"
#include "support/allocation_counter.hpp"

namespace hierarch {
namespace {

TEST(EstimationNoAllocation, EstimateIsAllocationFree) {
  const Model model = test::humanoidWithSensors(true);
  ContactWrenchEstimator estimator(model, test::humanoidSensorJoints(),
                                   {{"l_sole", ContactType::Wrench, Vector3::UnitZ()},
                                    {"r_sole", ContactType::Wrench, Vector3::UnitZ()},
                                    {"l_hand", ContactType::Force, Vector3::UnitZ()},
                                    {"l_hand", ContactType::Force, Vector3::UnitZ()},
                                    {"r_hand", ContactType::NormalForce, Vector3::UnitX()}});
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  const VectorX q = randomConfiguration(model, rng);
  VectorX v(model.nv), a(model.nv);
  for (int k = 0; k < model.nv; ++k) v[k] = normal(rng), a[k] = normal(rng);
  Matrix6X readings(6, 6);
  for (int k = 0; k < 36; ++k) readings.data()[k] = 10.0 * normal(rng);
  estimator.estimate(q, v, a, readings);  // warm-up
  test::startCountingAllocations();
  for (int n = 0; n < 10; ++n) estimator.estimate(q, v, a, readings);
  double sink = estimator.jointTorques().sum() + estimator.contactWrench(0).sum();
  sink += centerOfPressure(estimator.contactWrench(0)).point.x();
  EXPECT_EQ(test::stopCountingAllocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace hierarch

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
