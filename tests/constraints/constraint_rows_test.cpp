// The rows of every constraint of the `constraints` plugin, checked against
// the definition of what they constrain: the dynamics through forward
// dynamics and finite-difference generalised forces, contact accelerations
// and distances through finite differences along a trajectory, limits by
// integrating one control period at the bound, cones and CoP with forces
// known to be inside or outside.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hierarch/model.hpp"
#include "hierarch/problem/constraint.hpp"
#include "hierarch/registry/plugin_registry.hpp"
#include "hierarch/spatial/lie_group.hpp"
#include "support/test_models.hpp"
#include "viable_joint_bounds.hpp"

namespace hierarch {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Model loadModel(const std::string& name) {
  if (name == "three_link") return buildModelFromUrdfFile(test::testDataFile("three_link.urdf"));
  return buildModelFromUrdfFile(test::projectModel(name));
}

/// Creates a constraint as the controller does: `name` and `type` read from
/// its node, the rest by the constraint, unknown keys reported.
std::unique_ptr<Constraint> makeConstraint(const Model& model, const std::string& yaml, double dt = 0.001) {
  const ConfigNode node = ConfigNode::loadString(yaml, "test.yaml");
  const std::string name = node.get<std::string>("name");
  const std::string type = node.get<std::string>("type");
  std::unique_ptr<Constraint> c = PluginRegistry::global().createConstraint(type, ConstraintSetup{model, node, name, dt});
  node.checkNoUnknownKeys();
  return c;
}

struct ContactSpec {
  std::string name, frame;
  int dimension;
};

/// A model, its data, a random state and a layout with the given contacts.
struct Scene {
  Scene(const std::string& model_name, const std::vector<ContactSpec>& contacts, unsigned seed, double dt_ = 0.001)
      : model(loadModel(model_name)), data(model), rng(seed), dt(dt_) {
    std::vector<ContactDeclaration> declarations;
    for (const ContactSpec& c : contacts) declarations.push_back({c.name, model.frameIndex(c.frame), c.dimension});
    layout = VariableLayout(model, declarations);
    state.q = randomConfiguration(model, rng);
    state.v = random(model.nv, 1.0);
  }

  VectorX random(int n, double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    VectorX x(n);
    for (int i = 0; i < n; ++i) x[i] = u(rng);
    return x;
  }

  ControlContext context() {
    computeControlQuantities(model, data, state);
    return ControlContext{model, data, state, layout, 0.0, dt};
  }

  Model model;
  Data data;
  std::mt19937 rng;
  double dt;
  VariableLayout layout;
  RobotState state;
};

/// Largest violation of l <= A x <= u (<= 0 when satisfied).
double violation(const Constraint& c, const VectorX& x) {
  const VectorX ax = c.inequalityMatrix() * x;
  double worst = -kInf;
  for (int i = 0; i < c.numInequalities(); ++i)
    worst = std::max({worst, ax[i] - c.upperBound()[i], c.lowerBound()[i] - ax[i]});
  return worst;
}

/// Frame velocity (LOCAL) at time t along q(t) = q (+) (v t + a t^2 / 2), v(t) = v + a t.
Vector6 localVelocityAlong(const Model& model, const VectorX& q, const VectorX& v, const VectorX& a, int frame, double t) {
  Data d(model);
  VectorX qt(model.nq);
  integrate(model, q, v + 0.5 * t * a, t, qt);
  forwardKinematics(model, d, qt, v + t * a);
  return frameVelocity(model, d, frame, ReferenceFrame::Local);
}

/// Frame pose at q (+) (v t + a t^2 / 2).
Transform poseAlong(const Model& model, const VectorX& q, const VectorX& v, const VectorX& a, int frame, double t) {
  Data d(model);
  VectorX qt(model.nq);
  integrate(model, q, v + 0.5 * t * a, t, qt);
  forwardKinematics(model, d, qt);
  return d.oMf[frame];
}

/// Generalised force of the wrench w (dimension 3: force; 6: force and
/// moment) applied at a frame's origin in its own axes, by the principle of
/// virtual work with finite-difference frame displacements: component k is
/// w . (local displacement of the frame per unit of v-coordinate k).
VectorX generalizedForceFD(const Model& model, const VectorX& q, int frame, const VectorX& w) {
  const double eps = 1e-6;
  VectorX g(model.nv);
  VectorX dq = VectorX::Zero(model.nv);
  const Transform center = poseAlong(model, q, dq, dq, frame, 0.0);
  for (int k = 0; k < model.nv; ++k) {
    dq.setZero();
    dq[k] = 1.0;
    const Transform plus = poseAlong(model, q, dq, VectorX::Zero(model.nv), frame, eps);
    const Transform minus = poseAlong(model, q, dq, VectorX::Zero(model.nv), frame, -eps);
    const Vector3 linear = center.rotation.transpose() * (plus.translation - minus.translation) / (2 * eps);
    const Vector3 angular = log3(minus.rotation.transpose() * plus.rotation) / (2 * eps);
    g[k] = w.head<3>().dot(linear) + (w.size() == 6 ? w.tail<3>().dot(angular) : 0.0);
  }
  return g;
}

// --- Registry ----------------------------------------------------------------

TEST(ConstraintsPlugin, RegistersEveryType) {
  const PluginRegistry& registry = PluginRegistry::global();
  for (const char* type : {"equation-of-motion", "contact", "joint-position-limits", "joint-velocity-limits",
                           "torque-limits", "obstacle-plane", "friction-cone", "cop", "unilateral"})
    EXPECT_EQ(registry.providerOf("constraint", type), "hierarch-plugin-constraints.so") << type;
}

// --- Equation of motion --------------------------------------------------------

void checkEquationOfMotion(const std::string& model_name, const std::vector<ContactSpec>& contacts) {
  Scene s(model_name, contacts, 11);
  auto c = makeConstraint(s.model, "name: eom\ntype: equation-of-motion\n");
  c->setup(s.layout);
  ASSERT_EQ(c->numEqualities(), s.model.nv);
  ASSERT_EQ(c->numInequalities(), 0);
  ASSERT_EQ(c->equalityMatrix().cols(), s.layout.size());

  for (int trial = 0; trial < 3; ++trial) {
    s.state.q = randomConfiguration(s.model, s.rng);
    s.state.v = s.random(s.model.nv, 1.0);
    const VectorX tau = s.random(s.layout.numActuated(), 20.0);
    const VectorX w = s.random(s.layout.numWrenches(), 30.0);
    // Generalised force: S^T tau + sum_c J_c^T w_c, the latter by virtual work.
    VectorX force = VectorX::Zero(s.model.nv);
    force.segment(s.layout.actuatedOffset(), s.layout.numActuated()) = tau;
    for (const ContactVariable& cv : s.layout.contacts())
      force += generalizedForceFD(s.model, s.state.q, cv.frame, w.segment(cv.offset - s.layout.wrenchOffset(), cv.dimension));
    Data fd_data(s.model);
    ASSERT_TRUE(forwardDynamics(s.model, fd_data, s.state.q, s.state.v, force));

    c->update(s.context());
    VectorX x(s.layout.size());
    x.segment(s.layout.qddOffset(), s.model.nv) = fd_data.ddq;
    x.segment(s.layout.tauOffset(), s.layout.numActuated()) = tau;
    x.segment(s.layout.wrenchOffset(), s.layout.numWrenches()) = w;
    const double scale = 1.0 + force.norm();
    const VectorX residual = c->equalityMatrix() * x - c->equalityVector();
    EXPECT_LT(residual.norm(), 1e-6 * scale) << model_name << " trial " << trial;

    // A torque that differs by 1 Nm leaves exactly that residual on its row.
    VectorX wrong = x;
    wrong[s.layout.tauOffset()] += 1.0;
    const VectorX r2 = c->equalityMatrix() * wrong - c->equalityVector();
    EXPECT_NEAR(r2[s.layout.actuatedOffset()], -1.0, 1e-6 * scale);
    EXPECT_GT(r2.norm(), 0.99);
    if (s.layout.numWrenches() > 0) {
      wrong = x;
      wrong[s.layout.wrenchOffset() + 2] += 10.0;  // normal force of the first contact
      EXPECT_GT((c->equalityMatrix() * wrong - c->equalityVector()).norm(), 1e-2) << model_name;
    }
  }
}

TEST(EquationOfMotion, SatisfiedByForwardDynamicsFixedBase) {
  checkEquationOfMotion("kuka_lwr4", {});
  checkEquationOfMotion("kuka_lwr4", {{"ee", "lwr_ee", 3}});
  checkEquationOfMotion("kuka_lwr4", {{"ee", "lwr_ee", 6}, {"elbow", "lwr_elbow", 3}});
}

TEST(EquationOfMotion, SatisfiedByForwardDynamicsFloatingBase) {
  checkEquationOfMotion("humanoid32", {});
  checkEquationOfMotion("humanoid32", {{"left", "l_sole", 6}, {"right", "r_sole", 6}});
  checkEquationOfMotion("humanoid32", {{"left", "l_sole", 6}, {"hand", "r_hand", 3}});
}

// --- Contact -------------------------------------------------------------------

void checkContactRows(const std::string& model_name, const std::string& frame, const std::string& kind, int dim) {
  const Model model = loadModel(model_name);
  auto c = makeConstraint(model, "name: stick\ntype: contact\nframe: " + frame + "\ncontact_type: " + kind + "\n");
  const std::vector<ContactDeclaration> declared = c->declaredContacts();
  ASSERT_EQ(declared.size(), 1u);
  EXPECT_EQ(declared[0].name, "stick");
  EXPECT_EQ(declared[0].frame, model.frameIndex(frame));
  EXPECT_EQ(declared[0].dimension, dim);

  Scene s(model_name, {{"stick", frame, dim}}, 5);
  c->setup(s.layout);
  ASSERT_EQ(c->numEqualities(), dim);
  ASSERT_EQ(c->numInequalities(), 0);
  for (int trial = 0; trial < 3; ++trial) {
    s.state.q = randomConfiguration(s.model, s.rng);
    s.state.v = s.random(s.model.nv, 1.0);
    const VectorX a = s.random(s.model.nv, 2.0);
    c->update(s.context());
    // The row value J qdd + Jdot v is the frame acceleration, d/dt of its LOCAL velocity.
    VectorX x = VectorX::Zero(s.layout.size());
    x.head(s.model.nv) = a;
    const VectorX acceleration = c->equalityMatrix() * x - c->equalityVector();
    const double h = 1e-5;
    const int f = s.model.frameIndex(frame);
    const VectorX fd = (localVelocityAlong(s.model, s.state.q, s.state.v, a, f, h) -
                        localVelocityAlong(s.model, s.state.q, s.state.v, a, f, -h)) /
                       (2 * h);
    EXPECT_LT((acceleration - fd.head(dim)).norm(), 1e-6 * (1.0 + fd.norm())) << model_name << " " << frame;
    // Nothing on tau or the wrenches.
    EXPECT_EQ(c->equalityMatrix().rightCols(s.layout.size() - s.model.nv).norm(), 0.0);
  }
}

TEST(Contact, RowsAreTheFrameAccelerationPlanar) { checkContactRows("humanoid32", "l_sole", "planar", 6); }
TEST(Contact, RowsAreTheFrameAccelerationPoint) {
  checkContactRows("kuka_lwr4", "lwr_ee", "point", 3);
  checkContactRows("humanoid32", "r_hand", "point", 3);
}

TEST(Contact, ContactNameOverridesTheConstraintName) {
  const Model model = loadModel("humanoid32");
  auto c = makeConstraint(model, "name: c1\ntype: contact\nframe: r_sole\ncontact_type: point\ncontact_name: right_foot\n");
  ASSERT_EQ(c->declaredContacts().size(), 1u);
  EXPECT_EQ(c->declaredContacts()[0].name, "right_foot");
  EXPECT_EQ(c->declaredContacts()[0].dimension, 3);
}

TEST(Contact, BaumgarteTermPullsBackToTheFirstPose) {
  const double kp = 100.0, kd = 20.0;
  Scene s("humanoid32", {{"foot", "l_sole", 6}}, 8);
  auto c = makeConstraint(s.model, "name: foot\ntype: contact\nframe: l_sole\ncontact_type: planar\nkp: 100\nkd: 20\n");
  c->setup(s.layout);
  const int f = s.model.frameIndex("l_sole");
  c->update(s.context());
  const Transform reference = s.data.oMf[f];
  Vector6 expected = -frameAccelerationDrift(s.model, s.data, f, ReferenceFrame::Local) -
                     kd * frameVelocity(s.model, s.data, f, ReferenceFrame::Local);
  EXPECT_LT((c->equalityVector() - expected).norm(), 1e-9 * (1.0 + expected.norm()));

  // The robot moved: the error is the drift from the first pose, local axes.
  VectorX moved(s.model.nq);
  integrate(s.model, s.state.q, s.random(s.model.nv, 1.0), 0.05, moved);
  s.state.q = moved;
  c->update(s.context());
  const Transform& pose = s.data.oMf[f];
  Vector6 error;
  error.head<3>() = pose.rotation.transpose() * (pose.translation - reference.translation);
  error.tail<3>() = log3(reference.rotation.transpose() * pose.rotation);
  ASSERT_GT(error.norm(), 1e-3);
  expected = -frameAccelerationDrift(s.model, s.data, f, ReferenceFrame::Local) -
             kd * frameVelocity(s.model, s.data, f, ReferenceFrame::Local) - kp * error;
  EXPECT_LT((c->equalityVector() - expected).norm(), 1e-9 * (1.0 + expected.norm()));
}

// --- Joint position limits -------------------------------------------------------

/// The v coordinate a row bounds (its single non-zero, which must be a 1 on qdd).
int boundCoordinate(const Constraint& c, int row) {
  int column = -1;
  for (int j = 0; j < c.inequalityMatrix().cols(); ++j) {
    if (c.inequalityMatrix()(row, j) == 0.0) continue;
    EXPECT_EQ(column, -1) << "row " << row << " has several non-zeros";
    column = j;
  }
  EXPECT_GE(column, 0);
  return column;
}

const Body& bodyOfVelocity(const Model& model, int v) {
  for (const Body& b : model.bodies)
    if (b.nv == 1 && b.idx_v == v) return b;
  throw std::runtime_error("no joint");
}

void checkPositionLimits(const std::string& model_name, double margin, int expected_rows) {
  const double dt = 0.01;
  Scene s(model_name, {}, 21, dt);
  auto c = makeConstraint(
      s.model, "name: jl\ntype: joint-position-limits\nformulation: one-period\nmargin: " + std::to_string(margin) + "\n", dt);
  c->setup(s.layout);
  ASSERT_EQ(c->numInequalities(), expected_rows) << model_name;
  ASSERT_EQ(c->numEqualities(), 0);
  for (int trial = 0; trial < 3; ++trial) {
    s.state.q = randomConfiguration(s.model, s.rng);
    s.state.v = s.random(s.model.nv, 2.0);
    c->update(s.context());
    for (int i = 0; i < c->numInequalities(); ++i) {
      const int k = boundCoordinate(*c, i);
      ASSERT_LT(k, s.model.nv) << "a position-limit row acts on tau or a wrench";
      EXPECT_EQ(c->inequalityMatrix()(i, k), 1.0);
      const Body& joint = bodyOfVelocity(s.model, k);
      const double q = s.state.q[joint.idx_q], v = s.state.v[k];
      // One control period at the bound lands exactly on the (margined) limit.
      const double at_upper = q + v * dt + 0.5 * c->upperBound()[i] * dt * dt;
      const double at_lower = q + v * dt + 0.5 * c->lowerBound()[i] * dt * dt;
      EXPECT_NEAR(at_upper, s.model.upper_position[joint.idx_q] - margin, 1e-12) << joint.joint_name;
      EXPECT_NEAR(at_lower, s.model.lower_position[joint.idx_q] + margin, 1e-12) << joint.joint_name;
      // Integrating on the configuration manifold agrees (qdd held over dt).
      VectorX qdd = VectorX::Zero(s.model.nv);
      qdd[k] = c->upperBound()[i];
      VectorX q_next(s.model.nq);
      integrate(s.model, s.state.q, s.state.v + 0.5 * dt * qdd, dt, q_next);
      EXPECT_NEAR(q_next[joint.idx_q], s.model.upper_position[joint.idx_q] - margin, 1e-12);
    }
  }
}

TEST(JointPositionLimits, AtTheBoundOnePeriodLandsOnTheLimit) {
  checkPositionLimits("kuka_lwr4", 0.0, 7);
  checkPositionLimits("kuka_lwr4", 0.05, 7);
  const Model humanoid = loadModel("humanoid32");
  checkPositionLimits("humanoid32", 0.02, humanoid.nv - 6);  // every joint limited, no row on the free flyer
}

TEST(JointPositionLimits, ViableByDefaultWithTheUrdfVelocityLimitAndTheBraking) {
  // The default formulation's rows are viableBounds() of each joint with its
  // URDF limits and velocity limit, and the configured braking acceleration.
  Scene s("kuka_lwr4", {}, 5);
  auto c = makeConstraint(s.model, "name: jl\ntype: joint-position-limits\nmargin: 0.05\nbraking_acceleration: 4\n");
  c->setup(s.layout);
  ASSERT_EQ(c->numInequalities(), 7);
  for (int trial = 0; trial < 5; ++trial) {
    s.state.q = randomConfiguration(s.model, s.rng);
    s.state.v = s.random(s.model.nv, 2.0);
    c->update(s.context());
    for (int i = 0; i < 7; ++i) {
      const int k = boundCoordinate(*c, i);
      const Body& joint = bodyOfVelocity(s.model, k);
      const constraints::JointBoundLimits limits{s.model.lower_position[joint.idx_q] + 0.05,
                                                 s.model.upper_position[joint.idx_q] - 0.05,
                                                 s.model.velocity_limit[k], 4.0};
      const constraints::AccelerationBounds b = constraints::viableBounds(s.state.q[joint.idx_q], s.state.v[k], 0.001, limits);
      EXPECT_DOUBLE_EQ(c->lowerBound()[i], b.lower) << joint.joint_name;
      EXPECT_DOUBLE_EQ(c->upperBound()[i], b.upper) << joint.joint_name;
      EXPECT_GE(c->upperBound()[i], -4.0) << joint.joint_name;
    }
  }
  char text[64];
  c->describeInequality(3, text, sizeof text);
  EXPECT_STREQ(text, "joint 'lwr_joint_4'");
}

TEST(JointPositionLimits, UnknownFormulationIsRejectedWithTheKnownOnes) {
  const Model model = loadModel("kuka_lwr4");
  try {
    makeConstraint(model, "name: jl\ntype: joint-position-limits\nformulation: viabel\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'viable'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml:3"), std::string::npos) << e.what();
  }
}

TEST(JointPositionLimits, ContinuousJointsGetNoRow) {
  checkPositionLimits("three_link", 0.01, 2);
  Scene s("three_link", {}, 2);
  auto c = makeConstraint(s.model, "name: jl\ntype: joint-position-limits\n");
  c->setup(s.layout);
  std::vector<std::string> joints;
  for (int i = 0; i < c->numInequalities(); ++i)
    joints.push_back(bodyOfVelocity(s.model, boundCoordinate(*c, i)).joint_name);
  EXPECT_EQ(joints, (std::vector<std::string>{"shoulder", "slide"}));
}

TEST(JointPositionLimits, MarginLargerThanTheRangeIsRejected) {
  const Model model = loadModel("three_link");  // slide range 0.2 m
  try {
    makeConstraint(model, "name: jl\ntype: joint-position-limits\nmargin: 0.15\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:3: constraint 'jl': key 'margin'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("slide"), std::string::npos) << e.what();
  }
}

// --- Joint velocity limits -------------------------------------------------------

void checkVelocityRows(Scene& s, Constraint& c, const VectorX& vmax) {
  c.setup(s.layout);
  ASSERT_EQ(c.numInequalities(), s.model.numActuated());
  for (int trial = 0; trial < 3; ++trial) {
    s.state.v = s.random(s.model.nv, 3.0);
    c.update(s.context());
    for (int i = 0; i < c.numInequalities(); ++i) {
      const int k = boundCoordinate(c, i);
      ASSERT_GE(k, s.model.actuatedOffset());
      ASSERT_LT(k, s.model.nv);
      const double v = s.state.v[k], braking = 10.0;  // the default braking_acceleration
      if (std::abs(v) <= vmax[k]) {
        EXPECT_NEAR(v + c.upperBound()[i] * s.dt, vmax[k], 1e-12);
        EXPECT_NEAR(v + c.lowerBound()[i] * s.dt, -vmax[k], 1e-12);
      } else {  // faster than the limit: slow down by at most the braking acceleration
        EXPECT_DOUBLE_EQ(c.upperBound()[i], std::max((vmax[k] - v) / s.dt, -braking));
        EXPECT_DOUBLE_EQ(c.lowerBound()[i], std::min((-vmax[k] - v) / s.dt, braking));
      }
    }
  }
}

TEST(JointVelocityLimits, AtTheBoundTheNextVelocityIsTheLimit) {
  {
    Scene s("kuka_lwr4", {}, 3);
    auto c = makeConstraint(s.model, "name: vl\ntype: joint-velocity-limits\n");
    EXPECT_NEAR(s.model.velocity_limit[0], 1.91986217719, 1e-9);
    checkVelocityRows(s, *c, s.model.velocity_limit);
  }
  {
    Scene s("humanoid32", {}, 4);
    auto c = makeConstraint(s.model, "name: vl\ntype: joint-velocity-limits\n");
    checkVelocityRows(s, *c, s.model.velocity_limit);
  }
}

TEST(JointVelocityLimits, LimitOverrides) {
  Scene s("kuka_lwr4", {}, 3);
  VectorX vmax = VectorX::Constant(7, 0.7);
  auto scalar = makeConstraint(s.model, "name: vl\ntype: joint-velocity-limits\nlimit: 0.7\n");
  checkVelocityRows(s, *scalar, vmax);
  vmax << 1, 2, 3, 4, 5, 6, 7;
  auto list = makeConstraint(s.model, "name: vl\ntype: joint-velocity-limits\nlimit: [1, 2, 3, 4, 5, 6, 7]\n");
  checkVelocityRows(s, *list, vmax);
  vmax = s.model.velocity_limit;
  vmax[3] = 0.25;
  auto map = makeConstraint(s.model, "name: vl\ntype: joint-velocity-limits\nlimit: {lwr_joint_4: 0.25}\n");
  checkVelocityRows(s, *map, vmax);
}

// --- Torque limits ---------------------------------------------------------------

TEST(TorqueLimits, BoundsTauByTheEffort) {
  for (const char* name : {"kuka_lwr4", "humanoid32"}) {
    Scene s(name, {{"c", name == std::string("kuka_lwr4") ? "lwr_ee" : "l_sole", 6}}, 9);
    auto c = makeConstraint(s.model, "name: tl\ntype: torque-limits\n");
    c->setup(s.layout);
    ASSERT_EQ(c->numInequalities(), s.layout.numActuated());
    c->update(s.context());
    for (int i = 0; i < c->numInequalities(); ++i) {
      const int column = boundCoordinate(*c, i);
      ASSERT_GE(column, s.layout.tauOffset());
      ASSERT_LT(column, s.layout.wrenchOffset());
      const int k = column - s.layout.tauOffset();
      const double effort = s.model.effort_limit[s.layout.actuatedOffset() + k];
      EXPECT_EQ(c->upperBound()[i], effort);
      EXPECT_EQ(c->lowerBound()[i], -effort);
      // A torque at the limit satisfies the row, 1% above violates it.
      VectorX x = VectorX::Zero(s.layout.size());
      x[column] = effort;
      EXPECT_LE(violation(*c, x), 0.0);
      x[column] = -1.01 * effort;
      EXPECT_GT(violation(*c, x), 0.0);
    }
  }
  const Model kuka = loadModel("kuka_lwr4");
  EXPECT_EQ(kuka.effort_limit[0], 176.0);
}

TEST(TorqueLimits, LimitOverride) {
  Scene s("kuka_lwr4", {}, 9);
  auto c = makeConstraint(s.model, "name: tl\ntype: torque-limits\nlimit: {lwr_joint_1: 50}\n");
  c->setup(s.layout);
  c->update(s.context());
  EXPECT_EQ(c->upperBound()[0], 50.0);
  EXPECT_EQ(c->upperBound()[1], 176.0);
}

// --- Obstacle plane --------------------------------------------------------------

TEST(ObstaclePlane, VelocityDamperOnTheDistanceAndItsDerivatives) {
  const double ds = 0.02, di = 0.3, xi = 0.5, dt = 0.002;
  for (const char* model_name : {"kuka_lwr4", "humanoid32"}) {
    Scene s(model_name, {}, 17, dt);
    const std::string frame = model_name == std::string("kuka_lwr4") ? "lwr_ee" : "r_hand";
    const int f = s.model.frameIndex(frame);
    const Vector3 n = Vector3(0.3, -0.4, 1.2).normalized();
    Data d(s.model);
    forwardKinematics(s.model, d, s.state.q);
    for (const double distance : {0.1, 0.01, 0.5}) {
      const double offset = n.dot(d.oMf[f].translation) - distance;
      std::ostringstream offset_text;
      offset_text.precision(17);
      offset_text << offset;
      auto c = makeConstraint(s.model, "name: wall\ntype: obstacle-plane\nframe: " + frame +
                                            "\nnormal: [0.3, -0.4, 1.2]\noffset: " + offset_text.str() +
                                            "\nmin_distance: 0.02\ninfluence_distance: 0.3\ngain: 0.5\n",
                              dt);
      c->setup(s.layout);
      ASSERT_EQ(c->numInequalities(), 1);
      c->update(s.context());
      EXPECT_EQ(c->upperBound()[0], kInf);
      auto dist = [&](const VectorX& a, double t) {
        return n.dot(poseAlong(s.model, s.state.q, s.state.v, a, f, t).translation) - offset;
      };
      if (distance > di) {
        EXPECT_EQ(c->lowerBound()[0], -kInf) << "inactive beyond the influence distance";
        continue;
      }
      ASSERT_TRUE(std::isfinite(c->lowerBound()[0]));
      for (int trial = 0; trial < 2; ++trial) {
        const VectorX a = trial == 0 ? VectorX::Zero(s.model.nv) : s.random(s.model.nv, 3.0);
        const double h = 1e-4;
        const double d0 = dist(a, 0.0), dp = dist(a, h), dm = dist(a, -h);
        EXPECT_NEAR(d0, distance, 1e-12);
        const double rate = (dp - dm) / (2 * h);
        const double accel = (dp - 2 * d0 + dm) / (h * h);
        // Row: A a >= lower  <=>  ddot_d dt + d_dot >= -xi (d - ds) / (di - ds).
        VectorX x = VectorX::Zero(s.layout.size());
        x.head(s.model.nv) = a;
        const double lhs = (c->inequalityMatrix() * x)[0] - c->lowerBound()[0];
        const double expected = accel + (rate + xi * (d0 - ds) / (di - ds)) / dt;
        EXPECT_NEAR(lhs, expected, 1e-5 * (1.0 + std::abs(expected))) << model_name << " d=" << distance;
      }
    }
  }
}

// --- Friction cone ---------------------------------------------------------------

TEST(FrictionCone, InscribedPyramidWithNFacets) {
  const double mu = 0.6;
  const double pi = std::acos(-1.0);
  for (const int facets : {3, 4, 5, 8}) {
    for (const int dim : {3, 6}) {
      Scene s("humanoid32", {{"left", "l_sole", 6}, {"right", "r_sole", dim}}, 31);
      auto c = makeConstraint(s.model, "name: fc\ntype: friction-cone\ncontact: right\nmu: 0.6\nfacets: " +
                                           std::to_string(facets) + "\n");
      c->setup(s.layout);
      ASSERT_EQ(c->numInequalities(), facets);
      c->update(s.context());
      const int off = s.layout.contacts()[1].offset;
      // Only the force components of the right contact are touched.
      MatrixX a = c->inequalityMatrix();
      a.middleCols(off, 3).setZero();
      EXPECT_EQ(a.norm(), 0.0);
      auto force = [&](double fx, double fy, double fz) {
        VectorX x = s.random(s.layout.size(), 100.0);  // anything elsewhere
        x.segment(off, 3) = Vector3(fx, fy, fz);
        return x;
      };
      const double fz = 80.0;
      std::uniform_real_distribution<double> angle(0.0, 2 * pi);
      for (int trial = 0; trial < 50; ++trial) {
        const double phi = angle(s.rng);
        // Inside the inscribed circle: inside the pyramid.
        const double r_in = 0.999 * mu * std::cos(pi / facets) * fz;
        EXPECT_LE(violation(*c, force(r_in * std::cos(phi), r_in * std::sin(phi), fz)), 0.0);
        // Outside the cone: outside the pyramid.
        const double r_out = 1.001 * mu * fz;
        EXPECT_GT(violation(*c, force(r_out * std::cos(phi), r_out * std::sin(phi), fz)), 0.0);
      }
      // The pyramid's edges lie on the cone (inscribed, not circumscribed).
      for (int k = 0; k < facets; ++k) {
        const double theta = (2 * k + 1) * pi / facets;
        EXPECT_NEAR(violation(*c, force(mu * fz * std::cos(theta), mu * fz * std::sin(theta), fz)), 0.0, 1e-9);
      }
      // Pulling is outside; a pure push is inside.
      EXPECT_GT(violation(*c, force(0, 0, -1)), 0.0);
      EXPECT_LE(violation(*c, force(0, 0, 1)), 0.0);
    }
  }
}

TEST(FrictionCone, DefaultFacetsAndMinimumNormalForce) {
  Scene s("kuka_lwr4", {{"tip", "lwr_ee", 3}}, 1);
  auto c = makeConstraint(s.model, "name: fc\ntype: friction-cone\ncontact: tip\nmu: 0.5\nmin_normal_force: 5\n");
  c->setup(s.layout);
  ASSERT_EQ(c->numInequalities(), 4 + 1);
  VectorX x = VectorX::Zero(s.layout.size());
  x.segment(s.layout.wrenchOffset(), 3) = Vector3(0.1, 0.1, 6.0);
  EXPECT_LE(violation(*c, x), 0.0);
  x[s.layout.wrenchOffset() + 2] = 4.0;
  EXPECT_GT(violation(*c, x), 0.0);
}

TEST(FrictionCone, FacetCountsOutsideThreeToSixtyFourAreRejectedWithTheirLine) {
  // 2147483647 facets overflowed facets + 1 (a negative resize: a crash), 1e8
  // ran out of memory, 1e6 ran for minutes: the count is bounded.
  Scene s("kuka_lwr4", {{"tip", "lwr_ee", 3}}, 1);
  for (const std::string facets : {"2", "65", "1000000", "2147483647", "-3"}) {
    SCOPED_TRACE(facets);
    try {
      makeConstraint(s.model, "name: fc\ntype: friction-cone\ncontact: tip\nmu: 0.5\nfacets: " + facets + "\n");
      FAIL() << "no error";
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), "test.yaml:5: constraint 'fc': key 'facets': must be between 3 and 64, got " +
                                           facets);
    }
  }
  for (const std::string facets : {"1e8", "2147483648", "many"}) {  // not an int at all
    SCOPED_TRACE(facets);
    try {
      makeConstraint(s.model, "name: fc\ntype: friction-cone\ncontact: tip\nmu: 0.5\nfacets: " + facets + "\n");
      FAIL() << "no error";
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()),
                "test.yaml:5: constraint 'fc': key 'facets': expected an integer, got '" + facets + "'");
    }
  }
  auto c = makeConstraint(s.model, "name: fc\ntype: friction-cone\ncontact: tip\nmu: 0.5\nfacets: 64\n");
  c->setup(s.layout);
  EXPECT_EQ(c->numInequalities(), 64);
}

// --- CoP -------------------------------------------------------------------------

TEST(Cop, WrenchOfAForceAppliedInsideOrOutsideTheFoot) {
  Scene s("humanoid32", {{"left", "l_sole", 6}, {"right", "r_sole", 6}}, 41);
  auto c = makeConstraint(s.model, "name: cop\ntype: cop\ncontact: right\nx: [-0.05, 0.12]\ny: [-0.04, 0.03]\n");
  c->setup(s.layout);
  ASSERT_EQ(c->numInequalities(), 4);
  c->update(s.context());
  const int off = s.layout.contacts()[1].offset;
  // The wrench at the frame origin of forces f_i applied at points p_i of the sole.
  auto wrench = [&](const std::vector<std::pair<Vector3, Vector3>>& forces) {
    VectorX x = VectorX::Zero(s.layout.size());
    x.segment(s.layout.contacts()[0].offset, 6) = s.random(6, 50.0);  // the other foot: irrelevant
    for (const auto& [p, f] : forces) {
      x.segment<3>(off) += f;
      x.segment<3>(off + 3) += p.cross(f);
    }
    return x;
  };
  const Vector3 push(3.0, -2.0, 100.0);
  EXPECT_LE(violation(*c, wrench({{Vector3(0.0, 0.0, 0.0), push}})), 0.0);
  EXPECT_LE(violation(*c, wrench({{Vector3(0.11, 0.02, 0.0), push}})), 0.0);
  EXPECT_LE(violation(*c, wrench({{Vector3(-0.049, -0.039, 0.0), push}})), 0.0);
  EXPECT_GT(violation(*c, wrench({{Vector3(0.13, 0.0, 0.0), push}})), 0.0);
  EXPECT_GT(violation(*c, wrench({{Vector3(-0.06, 0.0, 0.0), push}})), 0.0);
  EXPECT_GT(violation(*c, wrench({{Vector3(0.0, 0.035, 0.0), push}})), 0.0);
  EXPECT_GT(violation(*c, wrench({{Vector3(0.0, -0.045, 0.0), push}})), 0.0);
  // A pressure field over the corners: the CoP is their weighted mean, inside.
  EXPECT_LE(violation(*c, wrench({{Vector3(0.12, 0.03, 0.0), Vector3(0, 0, 10)},
                                  {Vector3(-0.05, -0.04, 0.0), Vector3(0, 0, 30)},
                                  {Vector3(0.12, -0.04, 0.0), Vector3(0, 0, 5)}})),
            1e-12);
  // Exactly on an edge: active, not violated.
  EXPECT_NEAR(violation(*c, wrench({{Vector3(0.12, 0.0, 0.0), push}})), 0.0, 1e-12);
  // Pulling has no CoP inside anything.
  EXPECT_GT(violation(*c, wrench({{Vector3(0.0, 0.0, 0.0), Vector3(0, 0, -10)}})), 0.0);
}

// --- Unilateral ------------------------------------------------------------------

TEST(Unilateral, NormalForceAboveTheMinimum) {
  Scene s("humanoid32", {{"left", "l_sole", 6}, {"hand", "r_hand", 3}}, 2);
  auto c = makeConstraint(s.model, "name: push\ntype: unilateral\ncontact: hand\nmin_normal_force: 2.5\n");
  c->setup(s.layout);
  ASSERT_EQ(c->numInequalities(), 1);
  c->update(s.context());
  const int fz = s.layout.contacts()[1].offset + 2;
  VectorX x = s.random(s.layout.size(), 10.0);
  x[fz] = 2.6;
  EXPECT_LE(violation(*c, x), 0.0);
  x[fz] = 2.4;
  EXPECT_NEAR(violation(*c, x), 0.1, 1e-12);
  auto zero = makeConstraint(s.model, "name: push\ntype: unilateral\ncontact: left\n");
  zero->setup(s.layout);
  x[s.layout.contacts()[0].offset + 2] = -1e-3;
  EXPECT_GT(violation(*zero, x), 0.0);
  x[s.layout.contacts()[0].offset + 2] = 0.0;
  EXPECT_LE(violation(*zero, x), 0.0);
}

// --- Configuration errors ----------------------------------------------------------

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConstraintConfig, UnknownContactNamesTheKnownOnes) {
  Scene s("humanoid32", {{"left_foot", "l_sole", 6}, {"right_foot", "r_sole", 6}}, 1);
  for (const char* type : {"friction-cone", "cop", "unilateral"}) {
    const std::string extra = type == std::string("friction-cone") ? "mu: 0.5\n" : type == std::string("cop") ? "x: [-0.1, 0.1]\ny: [-0.05, 0.05]\n" : "";
    auto c = makeConstraint(s.model, "name: bad\ntype: " + std::string(type) + "\ncontact: left_fot\n" + extra);
    const std::string what = errorOf([&] { c->setup(s.layout); });
    EXPECT_NE(what.find("test.yaml:3: constraint 'bad': key 'contact'"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown contact 'left_fot'"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'left_foot'"), std::string::npos) << what;
    EXPECT_NE(what.find("'left_foot', 'right_foot'"), std::string::npos) << what;
  }
}

TEST(ConstraintConfig, CopNeedsAPlanarContact) {
  Scene s("humanoid32", {{"tip", "r_hand", 3}}, 1);
  auto c = makeConstraint(s.model, "name: cop\ntype: cop\nx: [-0.1, 0.1]\ny: [-0.05, 0.05]\ncontact: tip\n");
  const std::string what = errorOf([&] { c->setup(s.layout); });
  EXPECT_NE(what.find("test.yaml:5: constraint 'cop': key 'contact'"), std::string::npos) << what;
  EXPECT_NE(what.find("planar"), std::string::npos) << what;
}

TEST(ConstraintConfig, MissingAndBadKeys) {
  const Model model = loadModel("humanoid32");
  struct Case {
    std::string yaml, expected;
  };
  const std::vector<Case> cases = {
      {"name: wall\ntype: obstacle-plane\nframe: r_hand\ninfluence_distance: 0.3\ngain: 1\n",
       "test.yaml:1: constraint 'wall': missing required key 'normal'"},
      {"name: wall\ntype: obstacle-plane\nframe: r_hand\nnormal: [0, 0, 1]\ngain: 1\n",
       "test.yaml:1: constraint 'wall': missing required key 'influence_distance'"},
      {"name: wall\ntype: obstacle-plane\nframe: r_hand\nnormal: [0, 0, 0]\ninfluence_distance: 0.3\ngain: 1\n",
       "test.yaml:4: constraint 'wall': key 'normal'"},
      {"name: wall\ntype: obstacle-plane\nframe: r_hand\nnormal: [0, 1]\ninfluence_distance: 0.3\ngain: 1\n",
       "test.yaml:4: constraint 'wall': key 'normal': expected 3 numbers"},
      {"name: wall\ntype: obstacle-plane\nframe: r_hand\nnormal: [0, 0, 1]\nmin_distance: 0.4\ninfluence_distance: 0.3\n"
       "gain: 1\n",
       "test.yaml:6: constraint 'wall': key 'influence_distance'"},
      {"name: foot\ntype: contact\ncontact_type: planar\n", "test.yaml:1: constraint 'foot': missing required key 'frame'"},
      {"name: foot\ntype: contact\nframe: l_sol\ncontact_type: planar\n",
       "test.yaml:3: constraint 'foot': key 'frame': model 'humanoid32' has no frame 'l_sol' (did you mean 'l_sole'?)"},
      {"name: foot\ntype: contact\nframe: l_sole\ncontact_type: planer\n",
       "test.yaml:4: constraint 'foot': key 'contact_type': expected 'point' or 'planar', got 'planer'"},
      {"name: foot\ntype: contact\nframe: l_sole\n", "test.yaml:1: constraint 'foot': missing required key 'contact_type'"},
      {"name: fc\ntype: friction-cone\ncontact: c\n", "test.yaml:1: constraint 'fc': missing required key 'mu'"},
      {"name: fc\ntype: friction-cone\ncontact: c\nmu: 0.5\nfacets: 2\n",
       "test.yaml:5: constraint 'fc': key 'facets': must be between 3 and 64, got 2"},
      {"name: fc\ntype: friction-cone\ncontact: c\nmu: -1\n", "test.yaml:4: constraint 'fc': key 'mu'"},
      {"name: cop\ntype: cop\ncontact: c\nx: [0.1, -0.1]\ny: [-0.1, 0.1]\n", "test.yaml:4: constraint 'cop': key 'x'"},
      {"name: cop\ntype: cop\ncontact: c\nx: [-0.1, 0.1]\n", "test.yaml:1: constraint 'cop': missing required key 'y'"},
      {"name: u\ntype: unilateral\n", "test.yaml:1: constraint 'u': missing required key 'contact'"},
      {"name: vl\ntype: joint-velocity-limits\nlimit: {l_knee: -1}\n", "test.yaml:3: constraint 'vl': key 'limit'"},
      {"name: vl\ntype: joint-velocity-limits\nlimit: {l_kne: 1}\n",
       "test.yaml:3: constraint 'vl': key 'limit': model 'humanoid32' has no joint 'l_kne' (did you mean 'l_knee'?)"},
      {"name: tl\ntype: torque-limits\nlimit: [1, 2]\n", "test.yaml:3: constraint 'tl': key 'limit': expected 32 numbers"},
      {"name: vl\ntype: joint-velocity-limits\nlimt: 1\n", "test.yaml:3: unknown key 'limt' (did you mean 'limit'?)"},
  };
  for (const Case& c : cases) {
    const std::string what = errorOf([&] { makeConstraint(model, c.yaml); });
    EXPECT_NE(what.find(c.expected), std::string::npos) << "got:      " << what << "\nexpected: " << c.expected;
  }
}

}  // namespace
}  // namespace hierarch
