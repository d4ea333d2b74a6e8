// H4 (issue #6): what Bullet's btMultiBodyJointFeedback reports, on the
// smallest chain that shows it, built by hand (no URDF, no SimulationWorld):
//
//   fixed base --(revolute about y at the base origin)-- arm (m1, COM x1)
//              --(fixed joint at x = L)-- payload (m2, COM L + x2)
//
// with the feedback on the payload's fixed link. The ideal reading is the
// wrench the arm exerts on the payload: m2 (a2 - g) and, about the payload's
// COM, I2 alpha + omega x I2 omega. Bullet (stepSimulation) runs its
// articulated-body pass twice: once with gravity and the joint torques
// (velocities), once more after the constraint solve "for the constraint
// forces" (computeAccelerationsArticulatedBodyAlgorithmMultiDof with
// isConstraintPass = true) and ADDS that second pass's joint wrenches to the
// feedback. The second pass uses the contact/constraint forces instead of
// gravity, but the same joint torques (m_jointTorque, not cleared) and the
// same velocity terms. So Bullet 3.24 reads
//
//   ideal + (the joint wrench of the ABA with the joint torques and the
//            velocities, no gravity, no external force)
//
// (bullet3 issues #2966, #4451, #4604; the upstream fix, PR #4583, zeroes the
// torques of the second pass). These tests measure exactly that, in numbers:
//  * no joint torque, at rest (fixed joint, or an arm hanging down): Bullet's
//    feedback is m2 g to 1e-9, so our reading of its frames, axes and sign is
//    right (force = m_topVec, moment = m_bottomVec about the link COM, link
//    axes, parent side on child side);
//  * the arm held level by its gravity torque: Bullet's feedback minus m2 g is
//    the response of the payload to the torque alone, without gravity, to 1e-9;
//  * the arm spinning freely in zero gravity: the centripetal force read twice.
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointFeedback.h>
#include <LinearMath/btScalar.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace {

constexpr double kG = 9.81;
constexpr double kM1 = 1.2, kX1 = 0.15;   // arm: mass, COM from the pivot (along x at q = 0)
constexpr double kL = 0.30;               // arm: pivot to the payload's fixed joint
constexpr double kM2 = 0.7, kX2 = 0.05;   // payload: mass, COM beyond its fixed joint
const btVector3 kI1(0.004, 0.010, 0.011);  // principal moments at the COMs
const btVector3 kI2(0.0010, 0.0020, 0.0025);

struct Chain {
  enum class Joint { Revolute, Fixed };
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btMultiBody> mb;
  btMultiBodyJointFeedback feedback;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  double torque = 0.0;

  /// `axis`: the revolute joint's axis (link and world at q = 0).
  Chain(Joint joint, const btVector3& axis, double q0, double qd0, bool gravity) {
    mb = std::make_unique<btMultiBody>(2, 1.0, btVector3(1, 1, 1), /*fixedBase=*/true, /*canSleep=*/false);
    const btQuaternion identity(0, 0, 0, 1);
    if (joint == Joint::Revolute)
      mb->setupRevolute(0, kM1, kI1, -1, identity, axis, btVector3(0, 0, 0), btVector3(kX1, 0, 0), true);
    else
      mb->setupFixed(0, kM1, kI1, -1, identity, btVector3(0, 0, 0), btVector3(kX1, 0, 0), true);
    mb->setupFixed(1, kM2, kI2, 0, identity, btVector3(kL - kX1, 0, 0), btVector3(kX2, 0, 0), true);
    mb->finalizeMultiDof();
    mb->setLinearDamping(0);
    mb->setAngularDamping(0);
    mb->setMaxCoordinateVelocity(1e30);
    mb->setUseGyroTerm(true);
    if (joint == Joint::Revolute) {
      mb->setJointPos(0, q0);
      mb->setJointVel(0, qd0);
    }
    feedback.m_reactionForces.setZero();
    mb->getLink(1).m_jointFeedback = &feedback;
    world.setGravity(gravity ? btVector3(0, 0, -kG) : btVector3(0, 0, 0));
    world.addMultiBody(mb.get());
    mb->forwardKinematics(scratch_q, scratch_v);
  }
  ~Chain() {
    mb->getLink(1).m_jointFeedback = nullptr;
    world.removeMultiBody(mb.get());
  }
  void step(double dt = 1e-3) {
    mb->clearForcesAndTorques();
    if (mb->getLink(0).m_jointType == btMultibodyLink::eRevolute) mb->addJointTorque(0, torque);
    world.stepSimulation(dt, 0, dt);
    mb->forwardKinematics(scratch_q, scratch_v);
  }
  const btMatrix3x3& payloadRotation() const { return mb->getLink(1).m_cachedWorldTransform.getBasis(); }
  /// Bullet's feedback rotated into world axes (the moment stays about the payload's COM).
  btVector3 worldForce() const { return payloadRotation() * feedback.m_reactionForces.m_topVec; }
  btVector3 worldMoment() const { return payloadRotation() * feedback.m_reactionForces.m_bottomVec; }
};

void print(const char* what, const btVector3& f, const btVector3& m) {
  std::printf("%-34s f = (% .9f % .9f % .9f) N, m = (% .9f % .9f % .9f) N m\n", what, f.x(), f.y(), f.z(), m.x(),
              m.y(), m.z());
}

// Moment of inertia of the arm + payload about the joint axis (y), level.
double inertiaAboutY() {
  return kI1.y() + kM1 * kX1 * kX1 + kI2.y() + kM2 * (kL + kX2) * (kL + kX2);
}

TEST(BulletJointFeedback, FixedChainAtRestReadsThePayloadWeight) {
  Chain chain(Chain::Joint::Fixed, btVector3(0, 1, 0), 0, 0, true);
  for (int i = 0; i < 10; ++i) chain.step();
  print("fixed chain, Bullet:", chain.worldForce(), chain.worldMoment());
  EXPECT_NEAR(chain.worldForce().x(), 0.0, 1e-9);
  EXPECT_NEAR(chain.worldForce().y(), 0.0, 1e-9);
  EXPECT_NEAR(chain.worldForce().z(), kM2 * kG, 1e-9);
  EXPECT_NEAR(chain.worldMoment().length(), 0.0, 1e-9);
}

TEST(BulletJointFeedback, HangingArmWithoutTorqueReadsThePayloadWeight) {
  // The arm rotated about y so that it hangs straight down: at rest, tau = 0.
  Chain chain(Chain::Joint::Revolute, btVector3(0, 1, 0), M_PI / 2, 0, true);
  const btVector3 arm_dir = chain.payloadRotation() * btVector3(1, 0, 0);
  ASSERT_NEAR(arm_dir.z(), -1.0, 1e-12) << "the arm should hang down";
  for (int i = 0; i < 10; ++i) chain.step();
  print("hanging arm, Bullet:", chain.worldForce(), chain.worldMoment());
  EXPECT_LE(std::fabs(chain.mb->getJointVel(0)), 1e-12);
  EXPECT_NEAR(chain.worldForce().x(), 0.0, 1e-9);
  EXPECT_NEAR(chain.worldForce().y(), 0.0, 1e-9);
  EXPECT_NEAR(chain.worldForce().z(), kM2 * kG, 1e-9);
  EXPECT_NEAR(chain.worldMoment().length(), 0.0, 1e-9);
}

TEST(BulletJointFeedback, LevelArmHeldByItsGravityTorqueReadsTheTorqueTwice) {
  Chain chain(Chain::Joint::Revolute, btVector3(0, 1, 0), 0, 0, true);
  // Gravity torque about +y of the level arm: +g (m1 x1 + m2 (L + x2)); hold it.
  chain.torque = -kG * (kM1 * kX1 + kM2 * (kL + kX2));
  for (int i = 0; i < 10; ++i) chain.step();
  EXPECT_LE(std::fabs(chain.mb->getJointVel(0)), 1e-12);  // at rest: the torque balances gravity
  const btVector3 f = chain.worldForce(), m = chain.worldMoment();
  print("level arm held, ideal:", btVector3(0, 0, kM2 * kG), btVector3(0, 0, 0));
  print("level arm held, Bullet:", f, m);
  // The defect's prediction: the torque alone, no gravity, accelerates the
  // arm at alpha = tau / J about y; the payload's COM at (L + x2, 0, 0) then
  // accelerates by alpha y x (L + x2) x = -alpha (L + x2) z, and turns at alpha.
  const double alpha = chain.torque / inertiaAboutY();
  const btVector3 extra_force(0, 0, -kM2 * alpha * (kL + kX2));
  const btVector3 extra_moment(0, kI2.y() * alpha, 0);
  print("level arm held, ideal + torque again:", btVector3(0, 0, kM2 * kG) + extra_force, extra_moment);
  std::printf("Bullet %d: payload weight %.6f N, Bullet's f_z %.6f N (%.3f x)\n", BT_BULLET_VERSION, kM2 * kG, f.z(),
              f.z() / (kM2 * kG));
  if (BT_BULLET_VERSION > 324)
    GTEST_SKIP() << "the characterisation is of Bullet 3.24's feedback (Debian's package); this is "
                 << BT_BULLET_VERSION;
  EXPECT_NEAR(f.x(), 0.0, 1e-9);
  EXPECT_NEAR(f.y(), 0.0, 1e-9);
  EXPECT_NEAR(f.z(), kM2 * kG + extra_force.z(), 1e-9);
  EXPECT_NEAR((m - extra_moment).length(), 0.0, 1e-9);
  EXPECT_GT(f.z() - kM2 * kG, 0.1);  // the defect is not small: well above any tolerance
}

TEST(BulletJointFeedback, FreelySpinningArmReadsTheCentripetalForceTwice) {
  // Zero gravity, no torque, the arm spins about z at a constant rate.
  const double w = 3.0;
  Chain chain(Chain::Joint::Revolute, btVector3(0, 0, 1), 0, w, false);
  chain.step(1e-4);
  const btVector3 f = chain.worldForce(), m = chain.worldMoment();
  // The payload's COM on a circle of radius L + x2 about z: m2 w^2 (L + x2)
  // towards the axis; its own rotation at constant w needs no moment (the
  // principal axis z of I2 is the spin axis).
  const btVector3 to_axis = -(chain.payloadRotation() * btVector3(1, 0, 0));
  const double ideal = kM2 * w * w * (kL + kX2);
  print("spinning arm, Bullet:", f, m);
  std::printf("spinning arm: ideal centripetal %.6f N, Bullet %.6f N (%.3f x)\n", ideal, f.dot(to_axis),
              f.dot(to_axis) / ideal);
  if (BT_BULLET_VERSION > 324)
    GTEST_SKIP() << "the characterisation is of Bullet 3.24's feedback; this is " << BT_BULLET_VERSION;
  EXPECT_NEAR(f.dot(to_axis), 2 * ideal, 1e-3 * ideal);
  EXPECT_NEAR((f - f.dot(to_axis) * to_axis).length(), 0.0, 1e-3 * ideal);
}

}  // namespace
