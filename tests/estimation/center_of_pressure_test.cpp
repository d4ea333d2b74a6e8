// CoP, FRI and global CoP, including the counterexample of Nori et al. (2015,
// appendix B): a global CoP inside the support polygon while each foot's FRI
// is outside its sole.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hierarch/estimation/center_of_pressure.hpp"

namespace hierarch {
namespace {

Vector6 wrench(const Vector3& force, const Vector3& moment) {
  Vector6 w;
  w << force, moment;
  return w;
}

/// The wrench at the frame origin of a pure force applied at point p.
Vector6 forceAt(const Vector3& p, const Vector3& force) { return wrench(force, p.cross(force)); }

const PlanarRectangle kSole{-0.1, 0.1, -0.05, 0.05};

TEST(CenterOfPressure, IsThePressureWeightedMeanOfTheContactPoints) {
  const Vector3 corners[4] = {{0.1, 0.05, 0}, {0.1, -0.05, 0}, {-0.1, -0.05, 0}, {-0.1, 0.05, 0}};
  const double pressure[4] = {10.0, 30.0, 40.0, 20.0};
  Vector6 total = Vector6::Zero();
  Vector3 mean = Vector3::Zero();
  for (int k = 0; k < 4; ++k) {
    // Tangential friction forces change neither the CoP nor its existence.
    total += forceAt(corners[k], Vector3(0.3 * k, -0.2, pressure[k]));
    mean += pressure[k] / 100.0 * corners[k];
  }
  const PlanarPoint cop = centerOfPressure(total);
  ASSERT_TRUE(cop.ok());
  EXPECT_LE((cop.point - mean).norm(), 1e-15);
  EXPECT_TRUE(kSole.contains(cop.point));
  // A normal moment (twist about z) does not move it either.
  total[5] += 3.0;
  EXPECT_LE((centerOfPressure(total).point - mean).norm(), 1e-15);
}

TEST(CenterOfPressure, UndefinedWithoutNormalForce) {
  EXPECT_EQ(centerOfPressure(wrench(Vector3(1, 0, 0), Vector3(0, 1, 0))).status,
            PlanarPointStatus::NoNormalForce);
  EXPECT_EQ(centerOfPressure(wrench(Vector3(0, 0, -5), Vector3::Zero())).status,
            PlanarPointStatus::NoNormalForce);
  EXPECT_EQ(centerOfPressure(wrench(Vector3(0, 0, 0.5), Vector3::Zero()), 1.0).status,
            PlanarPointStatus::NoNormalForce);
  EXPECT_TRUE(centerOfPressure(wrench(Vector3(0, 0, 1.5), Vector3::Zero()), 1.0).ok());
  EXPECT_EQ(centerOfPressure(wrench(Vector3(0, 0, NAN), Vector3::Zero())).status,
            PlanarPointStatus::NoNormalForce);
}

TEST(FootRotationIndicator, IsTheCopWhileTheFootIsAtRestAndLeavesTheSoleUnderATippingMoment) {
  // Foot of 1.2 kg, CoM 3 cm above the sole and 2 cm forward; ankle 8 cm above.
  const double g = 9.81, foot_mass = 1.2;
  const Vector6 foot_weight = forceAt(Vector3(0.02, 0.0, 0.03), Vector3(0, 0, -foot_mass * g));
  const Transform sole_m_ankle(Matrix3::Identity(), Vector3(0, 0, 0.08));
  // The leg presses down with 300 N and a forward pitching moment.
  for (double pitch : {5.0, 40.0}) {
    const Vector6 ankle = wrench(Vector3(12.0, -3.0, -300.0), Vector3(1.0, pitch, 0.5));
    const Vector6 non_contact = sole_m_ankle.actForce(ankle) + foot_weight;
    const PlanarPoint fri = footRotationIndicator(non_contact);
    ASSERT_TRUE(fri.ok());
    // At rest the ground returns exactly -non_contact: its CoP is the FRI.
    const PlanarPoint cop = centerOfPressure(-non_contact);
    EXPECT_LE((fri.point - cop.point).norm(), 1e-15);
    // x = -tau_y / f_z with the weight's moment: (pitch * 1 + 0.02 * 11.772 ...) / 311.772.
    const double fz = 300.0 + foot_mass * g;
    EXPECT_NEAR(fri.point.x(), (pitch + 12.0 * 0.08 + 0.02 * foot_mass * g) / fz, 1e-14);
    EXPECT_EQ(kSole.contains(fri.point), pitch < 20.0);
  }
  // The leg lifting the foot: no ground reaction can hold it, no FRI.
  EXPECT_EQ(footRotationIndicator(wrench(Vector3(0, 0, 50.0), Vector3::Zero())).status,
            PlanarPointStatus::NoNormalForce);
}

TEST(GlobalCenterOfPressure, CombinesCoplanarContacts) {
  // Two feet 0.3 m apart, the right one yawed by 20 degrees.
  const Transform left(Matrix3::Identity(), Vector3(0.0, 0.15, 0.0));
  const Transform right(Eigen::AngleAxisd(0.35, Vector3::UnitZ()).toRotationMatrix(),
                        Vector3(0.05, -0.15, 0.0));
  const Vector3 p_left(0.02, 0.01, 0.0), p_right(-0.03, 0.0, 0.0);
  const std::vector<PlanarContact> contacts = {
      {left, forceAt(p_left, Vector3(1.0, 2.0, 200.0))},
      {right, forceAt(p_right, Vector3(-4.0, 0.5, 100.0))}};
  const PlanarPoint gcop = globalCenterOfPressure(contacts);
  ASSERT_TRUE(gcop.ok());
  const Vector3 expected = (200.0 * left.actPoint(p_left) + 100.0 * right.actPoint(p_right)) / 300.0;
  EXPECT_LE((gcop.point - expected).norm(), 1e-15);

  std::vector<PlanarContact> raised = contacts;
  raised[1].plane_M_contact.translation.z() = 0.01;
  EXPECT_EQ(globalCenterOfPressure(raised).status, PlanarPointStatus::NotCoplanar);
  std::vector<PlanarContact> tilted = contacts;
  tilted[0].plane_M_contact.rotation = Eigen::AngleAxisd(0.1, Vector3::UnitX()).toRotationMatrix();
  EXPECT_EQ(globalCenterOfPressure(tilted).status, PlanarPointStatus::NotCoplanar);
  EXPECT_EQ(globalCenterOfPressure({}).status, PlanarPointStatus::NoNormalForce);
}

// Nori et al., appendix B: two feet 2l apart, each with a sole 2h wide,
// h = l / 2 (the ankle height), and joint torques tau_1 = tau, tau_2 = 0,
// tau_3 = -tau. At equilibrium the feet must receive, per (28),
// f = (+-tau / l, m g / 2) and moments -+tau (1 + h / l): the global CoP stays
// midway whatever tau, while each foot's FRI, 3 tau / (m g) from its centre,
// leaves the sole as soon as tau > m g l / 6.
TEST(GlobalCenterOfPressure, InsideTheSupportPolygonWhileEachFootTips) {
  const double m = 60.0, g = 9.81, l = 0.2, h = l / 2.0;
  const PlanarRectangle sole{-h, h, -0.05, 0.05};  // width 2h along x
  const double threshold = m * g * l / 6.0;      // 19.62 N m
  // World plane frame midway; x from the left foot to the right foot, z up.
  const Transform left(Matrix3::Identity(), Vector3(-l, 0.0, 0.0));
  const Transform right(Matrix3::Identity(), Vector3(l, 0.0, 0.0));
  // Support polygon of the two soles: x in [-l - h, l + h].
  const PlanarRectangle support{-l - h, l + h, -0.05, 0.05};
  for (double tau : {10.0, 30.0}) {
    // Contact wrenches on the feet at equilibrium, in each foot's sole frame
    // (the moment about y is the planar moment, sign by the right-hand rule).
    const Vector6 on_left = wrench(Vector3(tau / l, 0.0, m * g / 2.0),
                                   Vector3(0.0, -tau * (1.0 + h / l), 0.0));
    const Vector6 on_right = wrench(Vector3(-tau / l, 0.0, m * g / 2.0),
                                    Vector3(0.0, tau * (1.0 + h / l), 0.0));
    // Each foot at rest: the rest of the robot and gravity exert the opposite.
    const PlanarPoint fri_left = footRotationIndicator(-on_left);
    const PlanarPoint fri_right = footRotationIndicator(-on_right);
    ASSERT_TRUE(fri_left.ok() && fri_right.ok());
    EXPECT_NEAR(fri_left.point.x(), 3.0 * tau / (m * g), 1e-15);    // towards the other foot
    EXPECT_NEAR(fri_right.point.x(), -3.0 * tau / (m * g), 1e-15);
    const PlanarPoint gcop = globalCenterOfPressure({{left, on_left}, {right, on_right}});
    ASSERT_TRUE(gcop.ok());
    EXPECT_NEAR(gcop.point.x(), 0.0, 1e-15);
    EXPECT_NEAR(gcop.point.y(), 0.0, 1e-15);
    EXPECT_TRUE(support.contains(gcop.point));
    const bool feet_hold = tau <= threshold;
    EXPECT_EQ(sole.contains(fri_left.point), feet_hold) << "tau = " << tau;
    EXPECT_EQ(sole.contains(fri_right.point), feet_hold) << "tau = " << tau;
    // At tau = 30 N m the FRI is 15.3 cm from each foot's centre, 5.3 cm past
    // the inner edge: the equilibrium wrenches need a CoP no unilateral sole
    // can produce, and both feet tip inwards, though the global CoP is midway.
  }
  EXPECT_NEAR(3.0 * threshold / (m * g), h, 1e-15);  // the FRI reaches the edge at the threshold
}

}  // namespace
}  // namespace hierarch
