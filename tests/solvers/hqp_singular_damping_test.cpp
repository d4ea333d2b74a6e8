// HQP's singularity-robust damping (solvers/hqp/singular_value_filter.hpp,
// docs/solvers.md "hqp"): the filter's singular values and damping law, and
// the solver near a kinematic singularity (the KUKA's straight arm, whose end
// effector cannot move along the arm): with the damping the accelerations stay
// bounded and vary continuously as the arm straightens, without it they grow
// as 1 / sigma; a well-conditioned level is left exact. The option `trace`
// writes one line per level.
#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "../../solvers/hqp/damped_direction_reference.hpp"
#include "../../solvers/hqp/singular_value_filter.hpp"
#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/qp/qp_backend.hpp"
#include "hierarch/registry/plugin_registry.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

/// A lower-trapezoidal m x k matrix with the given singular values (random
/// orthogonal factors, then made lower trapezoidal by an orthogonal rotation
/// on the right, as the HQP elimination leaves a level's rows).
MatrixX trapezoid(int m, const VectorX& sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n;
  const int k = static_cast<int>(sigma.size());
  MatrixX U = MatrixX::NullaryExpr(m, k, [&]() { return n(rng); });
  MatrixX V = MatrixX::NullaryExpr(k, k, [&]() { return n(rng); });
  U = Eigen::HouseholderQR<MatrixX>(U).householderQ() * MatrixX::Identity(m, k);
  V = Eigen::HouseholderQR<MatrixX>(V).householderQ() * MatrixX::Identity(k, k);
  const MatrixX A = U * sigma.asDiagonal() * V.transpose();
  // A = L Q with L lower trapezoidal: QR of A^T.
  Eigen::HouseholderQR<MatrixX> qr(A.transpose());
  return MatrixX(qr.matrixQR().topRows(k).triangularView<Eigen::Upper>()).transpose();
}

/// The damping the filter adds to 2 L^T L, as a matrix.
MatrixX addedDamping(const MatrixX& L, double eps, double lambda_max, double* largest) {
  solvers::SingularValueFilter filter;
  filter.reserve(static_cast<int>(L.rows()), static_cast<int>(L.cols()));
  MatrixX H = MatrixX::Zero(L.cols(), L.cols());
  *largest = filter.apply(L, H.topLeftCorner(L.cols(), L.cols()), eps, lambda_max);
  return H;
}

TEST(SingularValueFilter, DampsEachWeakDirectionByTheFilteringLaw) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    VectorX sigma(4);
    sigma << 1.0, 0.3, 0.05 * seed / 20.0, 1e-4 * seed;  // two below eps = 0.1
    const MatrixX L = trapezoid(6, sigma, seed);
    double largest = 0.0;
    const MatrixX D = addedDamping(L, 0.1, 0.2, &largest);
    // Expected: 2 sum lambda_i^2 v_i v_i^T, lambda_i^2 = 0.04 (1 - (s_i / 0.1)^2) below 0.1.
    Eigen::JacobiSVD<MatrixX> svd(L, Eigen::ComputeThinV);
    MatrixX expected = MatrixX::Zero(4, 4);
    double expected_largest = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double s = svd.singularValues()[i];
      if (s >= 0.1) continue;
      const double l2 = 0.04 * (1.0 - (s / 0.1) * (s / 0.1));
      expected += 2.0 * l2 * svd.matrixV().col(i) * svd.matrixV().col(i).transpose();
      expected_largest = std::max(expected_largest, l2);
    }
    EXPECT_LT((D - expected).cwiseAbs().maxCoeff(), 1e-12) << "seed " << seed;
    EXPECT_NEAR(largest, expected_largest, 1e-14);
  }
}

TEST(SingularValueFilter, LeavesAWellConditionedLevelUntouched) {
  VectorX sigma(3);
  sigma << 2.0, 1.0, 0.11;
  double largest = -1.0;
  const MatrixX D = addedDamping(trapezoid(5, sigma, 3), 0.1, 0.2, &largest);
  EXPECT_EQ(largest, 0.0);
  EXPECT_EQ(D.cwiseAbs().maxCoeff(), 0.0);
  // ... and damping 0 switches it off whatever the singular values.
  sigma << 2.0, 1.0, 1e-6;
  EXPECT_EQ(addedDamping(trapezoid(5, sigma, 4), 0.1, 0.0, &largest).cwiseAbs().maxCoeff(), 0.0);
}

// Continuous in the singular value: no jump as it crosses the threshold, and
// the damping tends to lambda_max^2 as it falls to 0.
TEST(SingularValueFilter, DampingIsContinuousInTheSmallestSingularValue) {
  double previous = 0.0;
  for (double s = 0.2; s > 1e-9; s *= 0.97) {
    VectorX sigma(2);
    sigma << 1.0, s;
    double largest = 0.0;
    addedDamping(trapezoid(3, sigma, 5), 0.1, 0.2, &largest);
    const double expected = s >= 0.1 ? 0.0 : 0.04 * (1.0 - s * s / 0.01);
    EXPECT_NEAR(largest, expected, 1e-12) << "sigma " << s;
    EXPECT_LE(std::abs(largest - previous), 0.04 * 2.0 * 0.03 + 1e-12) << "sigma " << s;  // |d lambda^2| <= 2 lambda_max^2 ds / eps
    previous = largest;
  }
  EXPECT_NEAR(previous, 0.04, 1e-9);
}

// --- The solver near the straight-arm singularity ----------------------------

std::unique_ptr<Controller> straightArm(const std::string& hqp_options) {
  const std::string yaml = "robot: {urdf: " + test::projectModel("kuka_lwr4") +
                           ", base: fixed}\n"
                           "tasks:\n"
                           "  - {name: ee, type: cartesian, frame: lwr_ee, mode: position, target: [0.1, 0.0, 1.5], kp: 30, kd: 20}\n"
                           "  - {name: posture, type: posture, kp: 30, kd: 20}\n"
                           "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
                           "levels: [[ee], [posture]]\n"
                           "solver: {type: hqp, hqp: {" + hqp_options + "}}\n";
  return Controller::fromConfig(ConfigNode::loadString(yaml, "straight_arm.yaml"));
}

/// q = 0 but joint 4 at `bend` (rad): the arm straightens as bend -> 0.
const Command& solveBent(Controller& c, double bend) {
  RobotState s = c.initialState();
  s.q.setZero();
  s.q[3] = bend;
  s.v.setZero();
  return c.update(s, 0.0);
}

TEST(HqpSingularDamping, AccelerationsStayBoundedAndContinuousAsTheArmStraightens) {
  auto damped = straightArm("");  // the defaults: damping on
  auto exact = straightArm("singular_damping: 0");
  double largest_damped = 0.0, largest_exact = 0.0, largest_step = 0.0;
  VectorX previous;
  for (double bend = 0.5; bend > 1e-5; bend *= 0.98) {
    const Command& d = solveBent(*damped, bend);
    ASSERT_EQ(d.status, SolveStatus::Optimal) << d.message;
    if (previous.size()) largest_step = std::max(largest_step, (d.qdd - previous).cwiseAbs().maxCoeff());
    previous = d.qdd;
    largest_damped = std::max(largest_damped, d.qdd.cwiseAbs().maxCoeff());
    const Command& e = solveBent(*exact, bend);
    ASSERT_EQ(e.status, SolveStatus::Optimal) << e.message;
    largest_exact = std::max(largest_exact, e.qdd.cwiseAbs().maxCoeff());
  }
  std::printf("[ straight arm ] largest |qdd| damped %.3g, exact %.3g; largest change between neighbouring bends %.3g\n",
              largest_damped, largest_exact, largest_step);
  // Measured: damped 223 (at sigma = eps, where the gain 1 / sigma meets sigma / eps^2), exact 4.3e6,
  // largest change 4.7 rad/s^2.
  EXPECT_LT(largest_damped, 300.0);
  EXPECT_GT(largest_exact, 100.0 * largest_damped);  // the exact level inverts sigma -> 0
  EXPECT_LT(largest_step, 10.0);                     // 2 % steps of the bend: no jump
}

// Far from the singularity the defaults leave the level exact: the same
// solution as with the damping off.
TEST(HqpSingularDamping, AWellConditionedLevelIsExact) {
  auto damped = straightArm("");
  auto exact = straightArm("singular_damping: 0");
  const VectorX a = solveBent(*damped, 1.2).qdd;
  const VectorX b = solveBent(*exact, 1.2).qdd;
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + b.cwiseAbs().maxCoeff()));
}

TEST(HqpSingularDamping, OptionsAreChecked) {
  EXPECT_THROW(straightArm("singular_damping: -1"), ConfigError);
  EXPECT_THROW(straightArm("singular_threshold: 0"), ConfigError);
}

// --- Where the damped directions are pulled (damped_direction_reference.hpp) --

TEST(DampedDirectionReference, HandOverWeightIsContinuousAndMonotone) {
  using solvers::handOverWeight;
  EXPECT_EQ(handOverWeight(0.5e-7, 1e-7, 1000.0), 1.0);
  EXPECT_EQ(handOverWeight(1e-7, 1e-7, 1000.0), 1.0);
  EXPECT_EQ(handOverWeight(1e-4, 1e-7, 1000.0), 0.0);
  EXPECT_NEAR(handOverWeight(std::sqrt(1e-7 * 1e-4), 1e-7, 1000.0), 0.5, 1e-12);  // the middle in log
  EXPECT_EQ(handOverWeight(1e-8, 1e-7, 0.0), 0.0);                                  // off
  double previous = 1.0;
  for (double s = 1e-7; s < 2e-4; s *= 1.01) {
    const double w = handOverWeight(s, 1e-7, 1000.0);
    EXPECT_LE(w, previous + 1e-15);
    EXPECT_LE(previous - w, 0.02) << s;  // 1 % steps in s: no jump
    previous = w;
  }
}

TEST(DampedDirectionReference, VelocityDampingCoordinateIsTheLeastSquaresOnTheAccelerationRows) {
  // x = [qdd (3), tau (2)]; u moves qdd and tau; the coordinate c brings
  // qdd + c u_q closest to -kv v.
  VectorX u(5), x(5), v(3);
  u << 0.6, 0.0, 0.0, 0.8, 0.0;
  x << 1.0, 2.0, 3.0, 4.0, 5.0;
  v << 0.5, 0.0, 0.0;
  const double c = solvers::velocityDampingCoordinate(u, x, v, 0, 10.0);
  EXPECT_NEAR(1.0 + c * 0.6, -5.0, 1e-12);  // the one acceleration u moves reaches -kv v exactly
  u << 0.0, 0.0, 0.0, 1.0, 0.0;               // moves no acceleration: no pull
  EXPECT_EQ(solvers::velocityDampingCoordinate(u, x, v, 0, 10.0), 0.0);
}

// The straight arm moving its elbow (joint 4) at 0.5 rad/s: the direction the
// end effector sees weakly is mostly joint 4's. Without a reference the damped
// level leaves it undamped; with singular_velocity_damping it follows -kv v.
TEST(HqpSingularDamping, DampedDirectionsFollowAVelocityDamper) {
  auto keep = straightArm("");
  auto damper = straightArm("singular_velocity_damping: 50");
  RobotState s = keep->initialState();
  s.q.setZero();
  s.q[3] = 1e-5;
  s.v.setZero();
  s.v[3] = 0.5;
  const Command& a = keep->update(s, 0.0);
  const Command& b = damper->update(s, 0.0);
  ASSERT_EQ(a.status, SolveStatus::Optimal) << a.message;
  ASSERT_EQ(b.status, SolveStatus::Optimal) << b.message;
  std::printf("[ straight arm ] joint 4 qdd: no reference %.4g, velocity damper %.4g (-kv v = -25)\n", a.qdd[3], b.qdd[3]);
  // Measured: -2.71 without a reference, -21.6 with the damper (the damped
  // direction is mostly, not only, joint 4's: the pull is its least squares).
  EXPECT_GT(std::abs(a.qdd[3] + 25.0), 15.0);
  EXPECT_NEAR(b.qdd[3], -25.0, 5.0);
}

// As the arm straightens through the rank threshold the weak direction passes
// from the end effector's level to the posture's (target joint 4 at 0.5 rad:
// it asks for 15 rad/s^2 there). Without the hand-over the command jumps when
// it does; with it the damped direction has moved to the posture's wish first.
TEST(HqpSingularDamping, HandOverMakesTheRankDropContinuous) {
  auto arm = [](const std::string& options) {
    const std::string yaml = "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n"
                             "tasks:\n"
                             "  - {name: ee, type: cartesian, frame: lwr_ee, mode: position, target: [0.1, 0.0, 1.5], kp: 30, kd: 20}\n"
                             "  - {name: posture, type: posture, target: [0, 0, 0, 0.5, 0, 0, 0], kp: 30, kd: 20}\n"
                             "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
                             "levels: [[ee], [posture]]\n"
                             "solver: {type: hqp, hqp: {" + options + "}}\n";
    return Controller::fromConfig(ConfigNode::loadString(yaml, "straight_arm.yaml"));
  };
  auto largestStep = [](Controller& c) {
    double largest = 0.0;
    VectorX previous;
    for (double bend = 1e-5; bend > 1e-11; bend *= 0.9) {
      const Command& d = solveBent(c, bend);
      EXPECT_EQ(d.status, SolveStatus::Optimal) << d.message;
      if (previous.size()) largest = std::max(largest, (d.qdd - previous).cwiseAbs().maxCoeff());
      previous = d.qdd;
    }
    return largest;
  };
  auto jump = arm(""), handover = arm("singular_handover: 1000");
  const double without = largestStep(*jump), with = largestStep(*handover);
  std::printf("[ straight arm ] largest change of qdd between neighbouring bends: %.3g without, %.3g with the hand-over\n",
              without, with);
  // Measured: 8.33 without, 3.00 with (what is left: the hand-over weights the
  // singular value, the elimination decides the rank on its pivots).
  EXPECT_GT(without, 5.0);
  EXPECT_LT(with, 0.5 * without);
}

TEST(HqpSingularDamping, ReferenceOptionsAreChecked) {
  EXPECT_THROW(straightArm("singular_velocity_damping: -1"), ConfigError);
  EXPECT_THROW(straightArm("singular_handover: 0.5"), ConfigError);
  EXPECT_THROW(straightArm("singular_handover: .inf"), ConfigError);
  EXPECT_NO_THROW(straightArm("singular_velocity_damping: 0, singular_handover: 0"));
}

// `trace: FILE`: a header and one line per level and step, with the singular
// values and the damping applied.
TEST(HqpSingularDamping, TraceWritesOneLinePerLevel) {
  const std::string path = (std::filesystem::temp_directory_path() / "hierarch_hqp_trace_test.csv").string();
  {
    auto c = straightArm("trace: " + path);
    solveBent(*c, 1e-3);
    solveBent(*c, 1.2);
  }
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);  // header, 2 steps x 2 levels
  EXPECT_EQ(lines[0].rfind("step,level,rows,free,rank,sigma_max,", 0), 0u);
  auto field = [](const std::string& l, int i) {
    std::stringstream s(l);
    std::string f;
    for (int k = 0; k <= i; ++k) std::getline(s, f, ',');
    return std::stod(f);
  };
  EXPECT_GT(field(lines[1], 11), 0.0);   // bent 1e-3: the end effector's level is damped
  EXPECT_EQ(field(lines[3], 11), 0.0);   // bent 1.2: exact
  EXPECT_EQ(field(lines[1], 1), 0.0);    // level 0
  EXPECT_EQ(field(lines[2], 1), 1.0);    // level 1
  std::filesystem::remove(path);
}

// A blended level switch runs a second HQP instance on the same options:
// the trace follows the instance configured last, one line per level and
// control step (numbered by the controller's time), never two writers.
TEST(HqpSingularDamping, TraceFollowsTheHierarchyInForceThroughABlendedSwitch) {
  const std::string path = (std::filesystem::temp_directory_path() / "hierarch_hqp_trace_blend.csv").string();
  {
    auto c = straightArm("trace: " + path);
    RobotState s = c->initialState();
    for (int k = 0; k < 3; ++k) c->update(s, 0.001 * k);
    c->setHierarchy({{"posture"}, {"ee"}}, 0.003, 0.002);
    for (int k = 3; k < 8; ++k) ASSERT_EQ(c->update(s, 0.001 * k).status, SolveStatus::Optimal);
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::pair<int, int>> step_level;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 13) << line;
    std::stringstream f(line);
    std::string step, level;
    std::getline(f, step, ',');
    std::getline(f, level, ',');
    step_level.emplace_back(std::stoi(step), std::stoi(level));
  }
  // 3 steps x 2 levels, then the posture on top sees every joint: the end
  // effector's level has no free direction left and writes no line.
  ASSERT_EQ(step_level.size(), 11u);
  for (std::size_t i = 0; i < step_level.size(); ++i) {
    const bool before = i < 6;
    EXPECT_EQ(step_level[i].first, before ? static_cast<int>(i / 2) + 1 : static_cast<int>(i) - 2);
    EXPECT_EQ(step_level[i].second, before ? static_cast<int>(i % 2) : 0);
  }
  std::filesystem::remove(path);
}

// --- A level QP's point is checked before it moves x ---------------------------

/// A backend that reports "optimal" for a point far outside the inequalities.
class LyingQp final : public QpBackend {
 public:
  const char* name() const override { return "lying"; }
  void reserve(int, int, int) override {}
  QpStatus solve(const QpProblem& problem, QpResult& result) override {
    result.x = Eigen::VectorXd::Constant(problem.g.size(), 1e6);
    result.status = QpStatus::Optimal;
    result.iterations = 1;
    return result.status;
  }
};

// The refused level is left unsolved (z = 0): x stays where the hard
// equalities put it, within the (wide) torque bound, and the Controller keeps
// the solver's command.
TEST(HqpLevelCheck, AnOptimalPointThatViolatesTheInequalitiesIsRefused) {
  PluginRegistry::global().addQpBackend("lying", [](const ConfigNode&) { return std::make_unique<LyingQp>(); });
  const std::string yaml = "robot: {urdf: " + test::projectModel("kuka_lwr4") +
                           ", base: fixed}\n"
                           "tasks:\n  - {name: posture, type: posture, kp: 30, kd: 20}\n"
                           "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
                           "  - {name: torques, type: torque-limits, limit: 1000}\n"
                           "levels: [[posture]]\nsolver: {type: hqp}\nqp: {type: lying}\n";
  auto c = Controller::fromConfig(ConfigNode::loadString(yaml, "lying.yaml"));
  const Command& cmd = c->update(c->initialState(), 0.0);
  EXPECT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
  EXPECT_LE(cmd.tau.cwiseAbs().maxCoeff(), 1000.0);
  EXPECT_LT(cmd.qdd.cwiseAbs().maxCoeff(), 1e3);  // not the backend's 1e6
}

}  // namespace
}  // namespace hierarch
