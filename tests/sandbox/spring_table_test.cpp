// The spring table against the analytic mass-spring-damper
//   m x'' + c x' + k (x - x0) = 0:  wd = w0 sqrt(1 - z^2), w0 = sqrt(k/m), z = c / (2 sqrt(k m)),
// released from x0 + 0.01 m without gravity, and its static sag m g / k with gravity.
#include <gtest/gtest.h>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <cmath>
#include <vector>

#include "hierarch/sandbox/spring_table.hpp"

namespace {

using hierarch::sandbox::SpringTable;
using hierarch::sandbox::SpringTableSpec;

struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

TEST(SpringTable, OscillationPeriodAndDampingMatchTheAnalyticModel) {
  World w;
  w.world.setGravity(btVector3(0, 0, 0));
  SpringTableSpec spec;  // defaults: k 2000 N/m, c 89 N s/m, m 5 kg
  spec.rest_height = 0.4;
  spec.initial_height = 0.41;
  SpringTable table(spec, 0.8, w.world);
  const double dt = 0.001, k = spec.stiffness, c = spec.damping, m = spec.top_mass;
  const double w0 = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m));
  const double wd = w0 * std::sqrt(1 - zeta * zeta);
  const double period = 2 * M_PI / wd;                              // 0.3508 s
  const double decrement = 2 * M_PI * zeta / std::sqrt(1 - zeta * zeta);  // log of successive peak ratio

  std::vector<double> t_cross, peaks;
  double prev = table.height() - spec.rest_height, prev_t = 0.0;
  double extreme = 0.0;
  for (int i = 1; i <= 1500; ++i) {
    table.applySpringForce();
    w.world.stepSimulation(dt, 0, dt);
    const double x = table.height() - spec.rest_height, t = i * dt;
    if (std::abs(x) > std::abs(extreme)) extreme = x;
    if ((prev > 0) != (x > 0)) {  // zero crossing, linearly interpolated
      t_cross.push_back(prev_t + dt * prev / (prev - x));
      peaks.push_back(std::abs(extreme));
      extreme = 0.0;
    }
    prev = x, prev_t = t;
  }
  ASSERT_GE(t_cross.size(), 4u);
  // Successive zero crossings are half a damped period apart.
  const double measured_period = (t_cross[3] - t_cross[1]);
  EXPECT_NEAR(measured_period, period, 0.01 * period) << "analytic " << period;
  // Peaks between crossings shrink by exp(-decrement / 2) per half period.
  const double measured_decrement = 2 * std::log(peaks[1] / peaks[2]);
  EXPECT_NEAR(measured_decrement, decrement, 0.03 * decrement) << "analytic " << decrement;
  RecordProperty("period_s", std::to_string(measured_period));
  RecordProperty("log_decrement", std::to_string(measured_decrement));
}

TEST(SpringTable, SagsByMgOverKUnderGravity) {
  World w;
  w.world.setGravity(btVector3(0, 0, -9.81));
  SpringTableSpec spec;
  SpringTable table(spec, 0.8, w.world);
  for (int i = 0; i < 5000; ++i) {
    table.applySpringForce();
    w.world.stepSimulation(0.001, 0, 0.001);
  }
  EXPECT_NEAR(spec.rest_height - table.height(), spec.top_mass * 9.81 / spec.stiffness, 1e-6);
  EXPECT_NEAR(table.velocity(), 0.0, 1e-6);
}

}  // namespace
