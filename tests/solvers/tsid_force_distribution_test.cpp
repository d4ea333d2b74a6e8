// TSID force distribution (issue 6, H2a/H3): the momentum-based distribution
// of Nori et al. and Arslan's torque-minimising one on humanoid32 on two feet.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "hierarch/model.hpp"
#include "hierarch/model/centroidal.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

// humanoid32 standing on both feet: the configuration up to `tasks:` (with
// `joints`, the initial joint values) and the feet's constraints.
std::string humanoidHeader(const std::string& joints = "") {
  return "robot: {urdf: " + test::projectModel("humanoid32") + ", base: floating}\n"
         "control_period: 0.001\n"
         "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]" + (joints.empty() ? "" : ", joints: " + joints) + "}\n"
         "tasks:\n";
}
const char* const kFeet =
    "  - {name: dynamics, type: equation-of-motion}\n"
    "  - {name: left_foot, type: contact, frame: l_sole, contact_type: planar}\n"
    "  - {name: right_foot, type: contact, frame: r_sole, contact_type: planar}\n";

std::string yaml(const std::string& distribution, const std::string& extra = "", const std::string& contacts = "") {
  std::ostringstream y;
  y << humanoidHeader()
    << "  - {name: com, type: com, kp: 30, kd: 12}\n"
    << "  - {name: posture, type: posture, kp: 10, kd: 6}\n"
    << "constraints:\n"
    << kFeet
    << "levels: [[com], [posture]]\n"
    << "solver: {type: tsid, tsid: {force_distribution: " << distribution
    << ", angular_momentum_gain: 2" << extra;
  if (!contacts.empty()) y << ", contacts: " << contacts;
  y << "}}\nqp: {type: active-set}\n";
  return y.str();
}

std::unique_ptr<Controller> make(const std::string& text) {
  return Controller::fromConfig(ConfigNode::loadString(text, "distribution.yaml"));
}

RobotState randomState(const Controller& c, std::mt19937& gen, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s = c.initialState();
  const Model& model = c.model();
  for (int k = 7; k < model.nq; ++k)
    s.q[k] = std::clamp(s.q[k] + spread * u(gen), model.lower_position[k], model.upper_position[k]);
  for (int k = 0; k < model.nv; ++k) s.v[k] = spread * u(gen);
  return s;
}

struct Wrenches {
  Matrix6X A;  // the map from the layout's wrenches (contact origins, local axes) to the total at the CoM
  Vector6 total;
};

Wrenches totalWrench(const Controller& c, const RobotState& s, const VectorX& w) {
  const Model& model = c.model();
  Data data(model);
  computeControlQuantities(model, data, s);
  centroidalMomentumMatrix(model, data, s.q);
  Wrenches out;
  out.A = Matrix6X::Zero(6, w.size());
  for (const ContactVariable& cv : c.layout().contacts()) {
    const Transform& X = data.oMf[cv.frame];
    const Vector3 p = X.translation - data.com;
    Matrix3 px;
    px << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    const int o = cv.offset - c.layout().wrenchOffset();
    out.A.block<3, 3>(0, o) = X.rotation;
    out.A.block<3, 3>(3, o) = px * X.rotation;
    out.A.block<3, 3>(3, o + 3) = X.rotation;
  }
  out.total = out.A * w;
  return out;
}

// A f + [m g; 0] = [m xdd*; -K_w L] with xdd* the CoM task's PD acceleration,
// and the accelerations realise that momentum rate (A_G qdd + A_G_dot v).
TEST(TsidForceDistribution, MomentumRateIsMetExactly) {
  auto c = make(yaml("momentum"));
  std::mt19937 gen(11);
  const double mass = c->model().totalMass();
  for (int trial = 0; trial < 20; ++trial) {
    const RobotState s = randomState(*c, gen, 0.2);
    const Command& cmd = c->update(s, 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    const auto& com = static_cast<const MotionTask&>(c->task("com"));
    const Vector3 xdd = com.vector() + com.drift();
    Data data(c->model());
    computeControlQuantities(c->model(), data, s);
    const Vector6 h = centroidalMomentum(c->model(), data, s.q, s.v);
    Vector6 target;
    target << mass * (xdd - c->model().gravity), -2.0 * h.tail<3>();
    const Wrenches w = totalWrench(*c, s, cmd.wrenches);
    EXPECT_LT((w.total - target).norm(), 1e-9 * (1.0 + target.norm())) << "trial " << trial;
    // The realised momentum rate from qdd matches the wrenches (gravity added).
    const Matrix6X& Ag = centroidalMomentumMatrix(c->model(), data, s.q);
    Vector6 hdot = Ag * cmd.qdd + centroidalMomentumDrift(c->model(), data, s.q, s.v);
    Vector6 expected = w.total;
    expected.head<3>() += mass * c->model().gravity;
    EXPECT_LT((hdot - expected).norm(), 1e-6 * (1.0 + expected.norm())) << "trial " << trial;
  }
}

// With angular_momentum_integral_gain K_i the angular part of the reference is
// -K_w L - K_i sum(dt L) over the control instants so far (Nava et al. 2016):
// at one state solved at t = 0, dt, 2 dt the integral is 1, 2, 3 dt L; a solve
// at the same instant does not integrate again, and time going back (a new
// run) restarts it.
TEST(TsidForceDistribution, AngularMomentumIntegralAccumulatesOncePerInstant) {
  auto c = make(yaml("momentum", ", angular_momentum_integral_gain: 7"));
  std::mt19937 gen(3);
  const RobotState s = randomState(*c, gen, 0.2);
  const double mass = c->model().totalMass(), dt = c->controlPeriod();
  Data data(c->model());
  computeControlQuantities(c->model(), data, s);
  const Vector3 L = centroidalMomentum(c->model(), data, s.q, s.v).tail<3>();
  ASSERT_GT(L.norm(), 1e-3);
  auto check = [&](double t, double instants) {
    const Command& cmd = c->update(s, t);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    const auto& com = static_cast<const MotionTask&>(c->task("com"));
    Vector6 target;
    target << mass * (com.vector() + com.drift() - c->model().gravity), -2.0 * L - 7.0 * instants * dt * L;
    const Vector6 total = totalWrench(*c, s, cmd.wrenches).total;
    EXPECT_LT((total - target).norm(), 1e-9 * (1.0 + target.norm())) << "t = " << t;
  };
  check(0.0, 1);
  check(dt, 2);
  check(dt, 2);  // the same instant again
  check(2 * dt, 3);
  check(0.0, 1);  // a new run
  EXPECT_THROW(make(yaml("momentum", ", angular_momentum_integral_gain: -1")), ConfigError);
}

// At rest with the CoM target at the CoM and the centres on a line through
// the CoM's ground projection, moment-free wrenches exist: the CoPs sit at the
// centres (to O(1/moment_weight)).
TEST(TsidForceDistribution, CopAtTheCentresWhenPossible) {
  auto probe = make(yaml("momentum"));
  Data data(probe->model());
  const RobotState s = probe->initialState();
  computeControlQuantities(probe->model(), data, s);
  centroidalMomentumMatrix(probe->model(), data, s.q);
  const double dx = data.com.x() - data.oMf[probe->model().frameIndex("l_sole")].translation.x();
  for (const double y_off : {0.0, 0.01}) {
    std::ostringstream contacts;
    contacts << "{left_foot: {centre: [" << dx << ", " << y_off << "]}, right_foot: {centre: [" << dx << ", " << -y_off
             << "]}}";
    auto c = make(yaml("momentum", ", moment_weight: 1.0e6", contacts.str()));
    const Command& cmd = c->update(s, 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    for (int foot = 0; foot < 2; ++foot) {
      const auto w = cmd.wrenches.segment<6>(6 * foot);
      const double cop_x = -w[4] / w[2], cop_y = w[3] / w[2];
      EXPECT_GT(w[2], 100.0);
      EXPECT_NEAR(cop_x, dx, 1e-5) << "foot " << foot;
      EXPECT_NEAR(cop_y, foot == 0 ? y_off : -y_off, 1e-5) << "foot " << foot;
    }
  }
}

// Arslan: the torque-minimising null-space term gives |tau| no larger than
// f_0 = 0, with the same total wrench and the same accelerations.
TEST(TsidForceDistribution, MinTorqueNeverIncreasesTheTorqueNorm) {
  auto momentum = make(yaml("momentum"));
  auto min_torque = make(yaml("min-torque"));
  std::mt19937 gen(5);
  double mean_ratio = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const RobotState s = randomState(*momentum, gen, 0.2);
    const Command a = momentum->update(s, 0.0);
    const Command& b = min_torque->update(s, 0.0);
    ASSERT_EQ(a.status, SolveStatus::Optimal) << a.message;
    ASSERT_EQ(b.status, SolveStatus::Optimal) << b.message;
    EXPECT_LE(b.tau.norm(), a.tau.norm() + 1e-9) << "trial " << trial;
    EXPECT_LT((b.qdd - a.qdd).norm(), 1e-7 * (1.0 + a.qdd.norm())) << "trial " << trial;
    const Vector6 ta = totalWrench(*momentum, s, a.wrenches).total, tb = totalWrench(*momentum, s, b.wrenches).total;
    EXPECT_LT((ta - tb).norm(), 1e-7 * (1.0 + ta.norm())) << "trial " << trial;
    mean_ratio += b.tau.norm() / a.tau.norm() / 20;
  }
  EXPECT_LT(mean_ratio, 0.99);  // and strictly lower on average
}

// Both feet's wrenches [f; m] inside their pyramids |f_x|, |f_y| <= mu f_z,
// with f_z >= min_fz and the CoP inside |x| <= cop_x, |y| <= cop_y.
void expectInsideFootBounds(const VectorX& wrenches, double mu, double min_fz, double cop_x, double cop_y) {
  for (int foot = 0; foot < 2; ++foot) {
    const auto w = wrenches.segment<6>(6 * foot);
    EXPECT_GE(w[2], min_fz - 1e-6) << "foot " << foot;
    EXPECT_LE(std::abs(w[0]), mu * w[2] + 1e-6) << "foot " << foot;
    EXPECT_LE(std::abs(w[1]), mu * w[2] + 1e-6) << "foot " << foot;
    EXPECT_LE(std::abs(w[4]), cop_x * w[2] + 1e-6) << "foot " << foot;
    EXPECT_LE(std::abs(w[3]), cop_y * w[2] + 1e-6) << "foot " << foot;
  }
}

// The constrained QP holds |M_x| <= 4, the friction pyramids, f_z >= 0 and the
// CoPs inside the soles.
TEST(TsidForceDistribution, MinTorqueBoundsAreHeld) {
  const std::string box = "{cop_x: [-0.07, 0.07], cop_y: [-0.03, 0.03]}";
  auto c = make(yaml("min-torque", ", friction: 1.0, max_moment_x: 4", "{left_foot: " + box + ", right_foot: " + box + "}"));
  std::mt19937 gen(3);
  int solved = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const RobotState s = randomState(*c, gen, 0.05);
    const Command& cmd = c->update(s, 0.0);
    if (cmd.status != SolveStatus::Optimal) continue;
    ++solved;
    expectInsideFootBounds(cmd.wrenches, 1.0, 0.0, 0.07, 0.03);
    for (int foot = 0; foot < 2; ++foot) EXPECT_LE(std::abs(cmd.wrenches[6 * foot + 3]), 4.0 + 1e-6) << "foot " << foot;
  }
  EXPECT_GE(solved, 25);
}

// ---- saturation: the admissible momentum rate closest to the reference ----

// min-torque with the bounds of scenario H5 (friction 0.5, CoP rectangles 1 cm
// inside the soles, f_z >= 5 N), optionally `saturation: {angular_weight}`.
std::string boundedYaml(const std::string& saturation) {
  const std::string box = "{cop_x: [-0.06, 0.06], cop_y: [-0.02, 0.02]}";
  return yaml("min-torque", ", friction: 0.5, min_normal_force: 5" + saturation,
              "{left_foot: " + box + ", right_foot: " + box + "}");
}

void expectInsideTheBounds(const VectorX& wrenches) { expectInsideFootBounds(wrenches, 0.5, 5.0, 0.06, 0.02); }

// Within reach the saturation changes nothing: where the bounded min-torque
// distribution solves, the saturated one gives the same total wrench (to the
// 1e-8 regularisation) and a torque norm no larger (the torque QP starts from
// another admissible point and reaches its optimum at least as well).
TEST(TsidForceDistribution, SaturationChangesNothingWithinReach) {
  auto plain = make(boundedYaml(""));
  auto saturated = make(boundedYaml(", saturation: {angular_weight: 0.1}"));
  std::mt19937 gen(5);
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const RobotState s = randomState(*plain, gen, 0.05);
    const Command& a = plain->update(s, 0.0);
    if (a.status != SolveStatus::Optimal) continue;
    ++compared;
    const Command& b = saturated->update(s, 0.0);
    ASSERT_EQ(b.status, SolveStatus::Optimal) << b.message;
    const Wrenches wa = totalWrench(*plain, s, a.wrenches), wb = totalWrench(*saturated, s, b.wrenches);
    EXPECT_LT((wa.total - wb.total).norm(), 1e-5 * (1.0 + wa.total.norm())) << "trial " << trial;
    EXPECT_LE(b.tau.norm(), a.tau.norm() + 1e-4 * (1.0 + a.tau.norm())) << "trial " << trial;
    expectInsideTheBounds(b.wrenches);
  }
  EXPECT_GE(compared, 15);
}

// Out of reach (the CoM target 0.1 m ahead: kp 0.1 = 3 m/s^2 forward, 89 N,
// within friction, but its pitch moment about the CoM, 48 N m, is beyond the
// 17.5 N m that the CoPs in the soles give) the bounded distribution is
// infeasible; saturated, the step solves inside the bounds, the linear
// momentum rate is kept closer than the angular one (angular_weight 0.1), and
// a large angular weight trades the other way.
TEST(TsidForceDistribution, SaturationKeepsTheLinearRateFirstOutOfReach) {
  auto plain = make(boundedYaml(""));
  auto linear_first = make(boundedYaml(", saturation: {angular_weight: 0.1}"));
  auto angular_first = make(boundedYaml(", saturation: {angular_weight: 10}"));
  const RobotState s = plain->initialState();
  Data data(plain->model());
  const Vector3 target = centerOfMass(plain->model(), data, s.q) + Vector3(0.1, 0.0, 0.0);
  Vector6 shortfall[2];
  int k = 0;
  for (Controller* c : {plain.get(), linear_first.get(), angular_first.get()}) {
    ASSERT_TRUE(c->task("com").setTarget(target));
    const Command& cmd = c->update(s, 0.0);
    if (c == plain.get()) {
      EXPECT_EQ(cmd.status, SolveStatus::Infeasible);
      continue;
    }
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    expectInsideTheBounds(cmd.wrenches);
    const double mass = c->model().totalMass();
    Vector6 reference;
    reference << mass * (30.0 * 0.1 * Vector3::UnitX() - c->model().gravity), Vector3::Zero();  // at rest: L = 0
    shortfall[k++] = totalWrench(*c, s, cmd.wrenches).total - reference;
  }
  const double linear_first_force = shortfall[0].head<3>().norm(), linear_first_moment = shortfall[0].tail<3>().norm();
  EXPECT_GT(linear_first_moment, 10.0);  // the pitch moment gives way ...
  EXPECT_LT(linear_first_force, 0.1 * linear_first_moment);  // ... before the forward force
  EXPECT_GT(shortfall[1].head<3>().norm(), 5.0 * linear_first_force);  // angular first: the force gives way
  EXPECT_LT(shortfall[1].tail<3>().norm(), linear_first_moment);
}

TEST(TsidForceDistribution, ConfigurationErrors) {
  EXPECT_THROW(make(yaml("magic")), ConfigError);
  EXPECT_THROW(make(yaml("momentum", ", com_task: posture")), ConfigError);
  // Per-contact options: an unknown contact name or key is named, not ignored.
  EXPECT_THROW(make(yaml("min-torque", "", "{left_fot: {cop_x: [-0.07, 0.07]}}")), ConfigError);
  EXPECT_THROW(make(yaml("min-torque", "", "{left_foot: {cop_z: [-0.07, 0.07]}}")), ConfigError);
  EXPECT_NO_THROW(make(yaml("min-torque", "", "{left_foot: {cop_x: [-0.07, 0.07], cop_y: [-0.03, 0.03]}}")));
  // saturation: min-torque only (its bounds), a positive angular weight, no unknown key.
  EXPECT_THROW(make(yaml("momentum", ", saturation: {angular_weight: 0.1}")), ConfigError);
  EXPECT_THROW(make(yaml("min-torque", ", saturation: {angular_weight: 0}")), ConfigError);
  EXPECT_THROW(make(yaml("min-torque", ", saturation: {angular_wieght: 0.1}")), ConfigError);
  EXPECT_NO_THROW(make(yaml("min-torque", ", saturation: {}")));
}

// ---- H2(b): point contacts, disabled contacts and wrench set-points --------

// Two feet (planar) and two forearm point contacts with world-axes wrench tasks
// as set-points; `arms`: the enabled flag of both forearm contacts.
std::string armsYaml(bool arms, const std::string& distribution = "momentum", const std::string& r_target = "[0, 0, 15]") {
  std::ostringstream y;
  y << humanoidHeader("{r_shoulder_pitch: -0.5, r_elbow: 1.0708, l_shoulder_pitch: -0.5, l_elbow: 1.0708}")
    << "  - {name: r_force, type: wrench, contact: r_arm, axes: world, target: " << r_target << "}\n"
    << "  - {name: l_force, type: wrench, contact: l_arm, axes: world, target: [1, -2, 12]}\n"
    << "  - {name: com, type: com, kp: 30, kd: 12}\n"
    << "  - {name: posture, type: posture, kp: 10, kd: 6}\n"
    << "constraints:\n"
    << kFeet
    << "  - {name: r_arm, type: contact, frame: r_forearm, contact_type: point, enabled: " << (arms ? "true" : "false") << "}\n"
    << "  - {name: l_arm, type: contact, frame: l_forearm, contact_type: point, enabled: " << (arms ? "true" : "false") << "}\n"
    << "levels: [[r_force, l_force, com], [posture]]\n"
    << "solver: {type: tsid, tsid: {force_distribution: " << distribution
    << ", angular_momentum_gain: 2}}\nqp: {type: active-set}\n";
  return y.str();
}

// The total wrench at the CoM of the layout's wrenches (origins, local axes), any contact size.
Vector6 totalAtCom(const Controller& c, const Data& data, const VectorX& w) {
  Vector6 total = Vector6::Zero();
  for (const ContactVariable& cv : c.layout().contacts()) {
    const Transform& X = data.oMf[cv.frame];
    const int o = cv.offset - c.layout().wrenchOffset();
    const Vector3 f = X.rotation * w.segment<3>(o);
    total.head<3>() += f;
    total.tail<3>() += (X.translation - data.com).cross(f);
    if (cv.dimension == 6) total.tail<3>() += X.rotation * w.segment<3>(o + 3);
  }
  return total;
}

Vector6 momentumRateTarget(Controller& c, const Data& data, const RobotState& s) {
  const auto& com = static_cast<const MotionTask&>(c.task("com"));
  const Vector3 xdd = com.vector() + com.drift();
  const Vector6 h = centroidalMomentum(c.model(), const_cast<Data&>(data), s.q, s.v);
  Vector6 target;
  target << c.model().totalMass() * (xdd - c.model().gravity), -2.0 * h.tail<3>();
  return target;
}

// Each arm's force (world axes) is its set-point to 1e-9, the feet take the
// rest: the total still meets the momentum-rate reference, and the
// accelerations realise it (Nori et al. eq. 16 with w_ra = w_d, w_la = w_d).
TEST(TsidForceDistribution, ArmSetPointsAreMetAndTheFeetTakeTheRest) {
  auto c = make(armsYaml(true));
  std::mt19937 gen(5);
  for (int trial = 0; trial < 10; ++trial) {
    const RobotState s = randomState(*c, gen, trial == 0 ? 0.0 : 0.1);
    const Command& cmd = c->update(s, 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    Data data(c->model());
    computeControlQuantities(c->model(), data, s);
    centroidalMomentumMatrix(c->model(), data, s.q);
    const VariableLayout& layout = c->layout();
    const auto force = [&](const char* name) {
      const ContactVariable& cv = layout.contacts()[layout.findContact(name)];
      return Vector3(data.oMf[cv.frame].rotation * cmd.wrenches.segment<3>(cv.offset - layout.wrenchOffset()));
    };
    EXPECT_LT((force("r_arm") - Vector3(0, 0, 15)).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((force("l_arm") - Vector3(1, -2, 12)).norm(), 1e-9) << "trial " << trial;
    const Vector6 target = momentumRateTarget(*c, data, s);
    EXPECT_LT((totalAtCom(*c, data, cmd.wrenches) - target).norm(), 1e-9 * (1.0 + target.norm())) << "trial " << trial;
    Vector6 hdot = centroidalMomentumMatrix(c->model(), data, s.q) * cmd.qdd + centroidalMomentumDrift(c->model(), data, s.q, s.v);
    Vector6 expected = totalAtCom(*c, data, cmd.wrenches);
    expected.head<3>() += c->model().totalMass() * c->model().gravity;
    EXPECT_LT((hdot - expected).norm(), 1e-6 * (1.0 + expected.norm())) << "trial " << trial;
    if (trial == 0) {  // at rest: the feet carry the weight minus the 27 N of the arms' vertical set-points
      const double feet_fz = cmd.wrenches[2] + cmd.wrenches[8];
      EXPECT_NEAR(feet_fz, c->model().totalMass() * 9.81 - 27.0, 0.5);
    }
  }
}

// Disabled contacts get no wrench (their set-points are dropped), the feet
// meet the momentum rate alone, as without the arms; enabling at run time
// brings the set-points in, disabling again takes them out.
TEST(TsidForceDistribution, DisabledContactsGetNoWrenchAndSwitchAtRunTime) {
  auto c = make(armsYaml(false));
  RobotState s = c->initialState();
  const Command& cmd = c->update(s, 0.0);
  ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
  const VariableLayout& layout = c->layout();
  const int r = layout.contacts()[layout.findContact("r_arm")].offset - layout.wrenchOffset();
  const int l = layout.contacts()[layout.findContact("l_arm")].offset - layout.wrenchOffset();
  EXPECT_LT(cmd.wrenches.segment<3>(r).norm(), 1e-12);
  EXPECT_LT(cmd.wrenches.segment<3>(l).norm(), 1e-12);
  Data data(c->model());
  computeControlQuantities(c->model(), data, s);
  centroidalMomentumMatrix(c->model(), data, s.q);
  const Vector6 target = momentumRateTarget(*c, data, s);
  EXPECT_LT((totalAtCom(*c, data, cmd.wrenches) - target).norm(), 1e-9 * (1.0 + target.norm()));
  c->setConstraintEnabled("r_arm", true);
  const Command& on = c->update(s, 0.001);
  ASSERT_EQ(on.status, SolveStatus::Optimal) << on.message;
  const Vector3 fr = data.oMf[c->model().frameIndex("r_forearm")].rotation * on.wrenches.segment<3>(r);
  EXPECT_LT((fr - Vector3(0, 0, 15)).norm(), 1e-9);
  EXPECT_LT(on.wrenches.segment<3>(l).norm(), 1e-12);
  c->setConstraintEnabled("r_arm", false);
  const Command& off = c->update(s, 0.002);
  ASSERT_EQ(off.status, SolveStatus::Optimal) << off.message;
  EXPECT_LT(off.wrenches.segment<3>(r).norm(), 1e-12);
}

// Set-points the contacts cannot meet together with the momentum rate are
// reported (Infeasible), not silently violated: here a "set-point" that asks
// the right arm for the whole weight and more while the feet are disabled.
TEST(TsidForceDistribution, InconsistentSetPointsAreInfeasible) {
  auto c = make(armsYaml(true, "momentum", "[0, 0, 400]"));
  c->setConstraintEnabled("left_foot", false);
  c->setConstraintEnabled("right_foot", false);
  const Command& cmd = c->update(c->initialState(), 0.0);
  EXPECT_EQ(cmd.status, SolveStatus::Infeasible);
}

TEST(TsidForceDistribution, MinTorqueRefusesPointContactsAndSetPoints) {
  EXPECT_THROW(make(armsYaml(true, "min-torque")), ConfigError);
}

}  // namespace
}  // namespace hierarch
