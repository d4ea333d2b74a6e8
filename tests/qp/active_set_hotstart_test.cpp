// The active-set backend's hotstart (ActiveSetQp::warm_start): every solve
// from the kept factors and working set must give the cold solve's result
// (x to 1e-8 relative, the same status), whatever changed between the
// problems: only g and the bounds (hot), H and A too (refactorised), the
// active set a lot, equality-like rows appearing, sides becoming infinite,
// infeasible problems and degenerate ones. The counters of the backend show
// which start was taken, so that each path is known to be exercised.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <random>
#include <vector>

#include "hierarch/qp/active_set_qp.hpp"
#include "qp/random_qp.hpp"

namespace hierarch {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double relativeDifference(const Eigen::VectorXd& x, const Eigen::VectorXd& reference) {
  return (x - reference).lpNorm<Eigen::Infinity>() / std::max(1.0, reference.lpNorm<Eigen::Infinity>());
}

// Moves the vectors of p by `step` (a random walk between neighbouring
// problems); with matrix_step > 0 also H (its diagonal, up) and A, relatively.
void perturb(QpProblem& p, std::mt19937& rng, double step, double matrix_step = 0.0) {
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int j = 0; j < p.numVariables(); ++j) p.g(j) += step * noise(rng);
  for (int i = 0; i < p.numEqualities(); ++i) p.b_eq(i) += step * noise(rng);
  for (int i = 0; i < p.numInequalities(); ++i) {
    const double shift = step * noise(rng);
    p.l(i) += shift;  // (infinite sides stay infinite; l == u rows stay so)
    p.u(i) += shift;
  }
  for (int j = 0; j < p.lb.size(); ++j) {
    const double shift = step * noise(rng);
    p.lb(j) += shift;
    p.ub(j) += shift;
  }
  if (matrix_step > 0.0) {
    for (int j = 0; j < p.numVariables(); ++j) p.H(j, j) *= 1.0 + matrix_step * std::abs(noise(rng));
    for (int j = 0; j < p.A.cols(); ++j)
      for (int i = 0; i < p.A.rows(); ++i) p.A(i, j) *= 1.0 + matrix_step * noise(rng);
    for (int j = 0; j < p.A_eq.cols(); ++j)
      for (int i = 0; i < p.A_eq.rows(); ++i) p.A_eq(i, j) *= 1.0 + matrix_step * noise(rng);
  }
}

struct Pair {
  ActiveSetQp hot, cold;
  QpResult hot_result, cold_result;
  Pair() { cold.warm_start = false; }
  // Solves p with both; expects the same status and, when optimal, the same x.
  void solveBoth(const QpProblem& p, const char* what, int k) {
    const QpStatus cold_status = cold.solve(p, cold_result);
    const QpStatus hot_status = hot.solve(p, hot_result);
    ASSERT_EQ(hot_status, cold_status) << what << " problem " << k << ": " << hot_result.message;
    if (cold_status == QpStatus::Optimal) {
      EXPECT_LE(relativeDifference(hot_result.x, cold_result.x), 1e-8) << what << " problem " << k;
    }
  }
};

test::RandomQpSpec spec(int n, int n_eq, int n_in, bool bounds, double active_fraction) {
  test::RandomQpSpec s;
  s.n = n;
  s.n_eq = n_eq;
  s.n_in = n_in;
  s.bounds = bounds;
  s.active_fraction = active_fraction;
  return s;
}

const test::RandomQpSpec kSpecs[] = {spec(20, 3, 20, true, 0.4), spec(60, 10, 50, true, 0.5),
                                     spec(100, 18, 76, false, 0.4), spec(40, 0, 60, true, 0.6),
                                     spec(30, 5, 0, true, 0.5)};

TEST(ActiveSetQpHotstart, EqualsColdOnSequencesOfNeighbouringProblems) {
  std::mt19937 rng(31);
  long hot_iterations = 0, cold_iterations = 0;
  for (const test::RandomQpSpec& s : kSpecs) {
    QpProblem p = test::randomKnownQp(rng, s).problem;
    Pair pair;
    for (int k = 0; k < 30; ++k) {
      pair.solveBoth(p, "neighbouring", k);
      hot_iterations += pair.hot_result.iterations;
      cold_iterations += pair.cold_result.iterations;
      perturb(p, rng, 1e-2);
    }
    EXPECT_EQ(pair.hot.startCounts().cold, 1) << s.n;
    EXPECT_EQ(pair.hot.startCounts().hot, 29) << s.n;
    EXPECT_EQ(pair.hot.startCounts().refactorised, 0) << s.n;
    EXPECT_EQ(pair.hot.startCounts().fallbacks, 0) << s.n;
  }
  EXPECT_LT(hot_iterations, cold_iterations / 5);
}

// Large moves: the active set changes a lot between two problems (many drops
// of wrong-signed multipliers, many additions): g moved by ~1 from the base's
// (the feasible set stays, so the problems stay feasible), the bounds by 1e-3.
TEST(ActiveSetQpHotstart, EqualsColdWhenTheActiveSetChangesALot) {
  std::mt19937 rng(32);
  long changes = 0;
  for (const test::RandomQpSpec& s : kSpecs) {
    const QpProblem base = test::randomKnownQp(rng, s).problem;
    Pair pair;
    std::vector<int> previous;
    for (int k = 0; k < 20; ++k) {
      QpProblem p = base;
      perturb(p, rng, 1e-3);
      for (int j = 0; j < p.numVariables(); ++j) p.g(j) += std::normal_distribution<double>(0.0, 1.0)(rng);
      pair.solveBoth(p, "large moves", k);
      ASSERT_EQ(pair.cold_result.status, QpStatus::Optimal) << k;
      std::vector<int> active = pair.hot.activeSet();
      std::sort(active.begin(), active.end());
      std::vector<int> difference;
      std::set_symmetric_difference(active.begin(), active.end(), previous.begin(), previous.end(),
                                    std::back_inserter(difference));
      if (k > 0) changes += static_cast<long>(difference.size());
      previous = active;
    }
    EXPECT_EQ(pair.hot.startCounts().hot, 19) << s.n;
    EXPECT_EQ(pair.hot.startCounts().fallbacks, 0) << s.n;
  }
  EXPECT_GE(changes, 200);  // The working sets did change (constraints in or out, in all).
}

TEST(ActiveSetQpHotstart, EqualsColdWhenHAndAChange) {
  std::mt19937 rng(33);
  for (const test::RandomQpSpec& s : kSpecs) {
    QpProblem p = test::randomKnownQp(rng, s).problem;
    Pair pair;
    for (int k = 0; k < 20; ++k) {
      pair.solveBoth(p, "H and A moved", k);
      perturb(p, rng, 1e-2, k % 3 == 2 ? 0.0 : 1e-3);  // every third: vectors only
    }
    EXPECT_GE(pair.hot.startCounts().refactorised, 12) << s.n;
    EXPECT_GE(pair.hot.startCounts().hot, 5) << s.n;
    EXPECT_EQ(pair.hot.startCounts().fallbacks, 0) << s.n;
  }
}

// A long run of moving matrices (a controller whose H changes every period:
// the copies for the comparison are then made only every few solves), then
// matrices that stay: the hot start comes back within a few solves.
TEST(ActiveSetQpHotstart, HotAgainAfterALongRunOfMovingMatrices) {
  std::mt19937 rng(40);
  QpProblem p = test::randomKnownQp(rng, kSpecs[1]).problem;
  Pair pair;
  for (int k = 0; k < 40; ++k) {
    pair.solveBoth(p, "moving, then still", k);
    perturb(p, rng, 1e-2, k < 20 ? 1e-3 : 0.0);
  }
  EXPECT_GE(pair.hot.startCounts().hot, 10);
  EXPECT_LE(pair.hot.startCounts().refactorised, 30);
  EXPECT_EQ(pair.hot.startCounts().fallbacks, 0);
}

// Working sets that nearly fill the variables (as on HQP's levels with active
// bounds): with H and A moving, the kept working set is checked on its null
// space first; its point must be the cold solve's, and with the check off the
// same (the rebuild in the H^-1 metric). Every other period only the vectors
// move (HQP's refinement steps): the null-space factors are reused.
const test::RandomQpSpec kNearlyFull[] = {spec(30, 0, 60, false, 0.95), spec(20, 2, 40, true, 0.95),
                                          spec(40, 5, 80, false, 0.95)};

TEST(ActiveSetQpHotstart, NullSpaceCheckEqualsColdWhenTheWorkingSetNearlyFillsTheVariables) {
  std::mt19937 rng(41);
  for (const test::RandomQpSpec& s : kNearlyFull) {
    QpProblem p = test::randomKnownQp(rng, s).problem;
    Pair pair, without;
    without.hot.null_space_check = false;
    for (int k = 0; k < 40; ++k) {
      pair.solveBoth(p, "nearly full", k);
      without.solveBoth(p, "nearly full, no check", k);
      ASSERT_EQ(pair.cold_result.status, QpStatus::Optimal) << k;
      EXPECT_LE(relativeDifference(pair.hot_result.x, without.hot_result.x), 1e-9) << s.n << " problem " << k;
      perturb(p, rng, 1e-3, k % 2 == 0 ? 1e-3 : 0.0);
    }
    const ActiveSetQp::StartCounts& c = pair.hot.startCounts();
    EXPECT_GE(c.null_space, 30) << s.n << ": the check should take most of the hot starts";
    EXPECT_GE(c.refactorised, 19) << s.n;
    EXPECT_EQ(c.fallbacks, 0) << s.n;
    EXPECT_EQ(without.hot.startCounts().null_space, 0) << s.n;
  }
}

// p with `extra` trailing variables no constraint touches and H does not
// couple (as an HQP level's padding): H_jj = 3, g_j random.
QpProblem padded(const QpProblem& p, int extra, std::mt19937& rng) {
  const int n = p.numVariables();
  QpProblem out;
  out.resize(n + extra, p.numEqualities(), p.numInequalities());
  out.H.setZero();
  out.H.topLeftCorner(n, n) = p.H;
  out.H.diagonal().tail(extra).setConstant(3.0);
  out.g.head(n) = p.g;
  for (int j = n; j < n + extra; ++j) out.g(j) = std::normal_distribution<double>(0.0, 1.0)(rng);
  out.A_eq.setZero();
  out.A_eq.leftCols(n) = p.A_eq;
  out.b_eq = p.b_eq;
  out.A.setZero();
  out.A.leftCols(n) = p.A;
  out.l = p.l;
  out.u = p.u;
  if (p.lb.size() == 0) {
    out.lb.resize(0);
    out.ub.resize(0);
  } else {
    out.lb.head(n) = p.lb;
    out.ub.head(n) = p.ub;
    out.lb.tail(extra).setConstant(-kInf);
    out.ub.tail(extra).setConstant(kInf);
  }
  return out;
}

// Padding variables are solved apart (x_j = -g_j / H_jj): the check works on
// the coupled ones, with a working set that fills them (no null space left).
TEST(ActiveSetQpHotstart, NullSpaceCheckSolvesUncoupledTrailingVariablesApart) {
  std::mt19937 rng(43);
  for (const test::RandomQpSpec& s : kNearlyFull) {
    QpProblem p = test::randomKnownQp(rng, s).problem;
    Pair pair;
    for (int k = 0; k < 30; ++k) {
      const QpProblem wide = padded(p, 12, rng);
      pair.solveBoth(wide, "padded", k);
      ASSERT_EQ(pair.cold_result.status, QpStatus::Optimal) << k;
      EXPECT_NEAR(pair.hot_result.x(s.n), -wide.g(s.n) / 3.0, 1e-14) << k;
      perturb(p, rng, 1e-3, 1e-3);
    }
    EXPECT_GE(pair.hot.startCounts().null_space, 20) << s.n;
    EXPECT_EQ(pair.hot.startCounts().fallbacks, 0) << s.n;
  }
}

// A row fixed (l == u) joins the working set; made one-sided again with the
// matrices unchanged, its multiplier needs its sign once more: the re-solve on
// the kept null-space factors reads which rows are equality-like again.
TEST(ActiveSetQpHotstart, NullSpaceCheckReadsEqualityLikeRowsAgain) {
  std::mt19937 rng(44);
  long rechecked = 0;
  for (int trial = 0; trial < 12; ++trial) {
    QpProblem p = test::randomKnownQp(rng, kNearlyFull[0]).problem;
    Pair pair;
    pair.solveBoth(p, "start", trial);
    int row = -1;  // an inactive row
    for (int i = 0; i < p.numInequalities() && row < 0; ++i) {
      const double ax = p.A.row(i).dot(pair.cold_result.x);
      if (ax > p.l(i) + 0.2 && ax < p.u(i) - 0.2) row = i;
    }
    ASSERT_GE(row, 0) << trial;
    const double value = p.A.row(row).dot(pair.cold_result.x) + (trial % 2 == 0 ? 0.05 : -0.05);
    const double lower = p.l(row), upper = p.u(row);
    p.l(row) = p.u(row) = value;
    for (int k = 0; k < 3; ++k) {  // H and A move: the check factorises with the fixed row
      perturb(p, rng, 0.0, 1e-4);
      pair.solveBoth(p, "fixed row", trial);
    }
    const long before = pair.hot.startCounts().null_space + pair.hot.startCounts().null_space_refused;
    p.l(row) = value;  // one-sided again (lower side at the fixed value), the same matrices
    p.u(row) = kInf;
    pair.solveBoth(p, "one-sided again", trial);
    p.l(row) = lower;
    p.u(row) = upper;
    pair.solveBoth(p, "as at first", trial);
    rechecked += pair.hot.startCounts().null_space + pair.hot.startCounts().null_space_refused - before;
    // (Fixing the row: the kept working set's point violates it, the hotstart ends with an
    // equality-like row outside the working set and falls back to the cold solve, once.)
    EXPECT_LE(pair.hot.startCounts().fallbacks, 1) << trial;
  }
  EXPECT_GE(rechecked, 6);  // the re-solves did go through the check
}

// The same with large moves of g (the kept working set is often no longer
// optimal: the check refuses it and the dual iterations go on from it).
TEST(ActiveSetQpHotstart, NullSpaceCheckRefusesAWorkingSetThatIsNoLongerOptimal) {
  std::mt19937 rng(42);
  long refused = 0, taken = 0;
  for (const test::RandomQpSpec& s : kNearlyFull) {
    const QpProblem base = test::randomKnownQp(rng, s).problem;
    Pair pair;
    QpProblem p = base;
    for (int k = 0; k < 20; ++k) {
      perturb(p, rng, 1e-3, 1e-3);
      QpProblem moved = p;
      for (int j = 0; j < moved.numVariables(); ++j) moved.g(j) += 0.3 * std::normal_distribution<double>(0.0, 1.0)(rng);
      pair.solveBoth(moved, "nearly full, large moves", k);
      ASSERT_EQ(pair.cold_result.status, QpStatus::Optimal) << k;
    }
    const ActiveSetQp::StartCounts& c = pair.hot.startCounts();
    refused += c.null_space_refused;
    taken += c.null_space;
    EXPECT_EQ(c.fallbacks, 0) << s.n;
  }
  EXPECT_GE(refused, 10);
  EXPECT_GE(taken, 10);
}

// A completely different problem of the same sizes: the kept working set is
// wrong (and may be dependent in the new A), the answer is not.
TEST(ActiveSetQpHotstart, EqualsColdOnUnrelatedProblemsOfTheSameSizes) {
  std::mt19937 rng(34);
  Pair pair;
  for (int k = 0; k < 15; ++k) pair.solveBoth(test::randomKnownQp(rng, kSpecs[1]).problem, "unrelated", k);
  EXPECT_EQ(pair.hot.startCounts().refactorised, 14);
}

// Rows becoming equality-like (l == u) outside the working set, and active
// sides becoming infinite, between two problems with the same matrices.
TEST(ActiveSetQpHotstart, EqualityLikeRowsAndInfiniteSidesChange) {
  std::mt19937 rng(35);
  const test::KnownQp known = test::randomKnownQp(rng, spec(40, 4, 40, true, 0.5));
  Pair pair;
  pair.solveBoth(known.problem, "base", 0);
  const std::vector<int> active = pair.hot.activeSet();
  // Every active row side made infinite: those leave the working set.
  QpProblem relaxed = known.problem;
  for (int id : active) {
    const int k = id - 4;
    if (k < 0 || k >= 80) continue;
    if (relaxed.l(k / 2) == relaxed.u(k / 2)) continue;
    (k % 2 == 0 ? relaxed.l(k / 2) : relaxed.u(k / 2)) = k % 2 == 0 ? -kInf : kInf;
  }
  pair.solveBoth(relaxed, "active sides made infinite", 1);
  // An inactive row fixed at its value plus 0.1, and a fixed variable.
  QpProblem fixed = known.problem;
  for (int i = 0; i < 40; ++i) {
    if (std::isfinite(fixed.l(i)) && std::isfinite(fixed.u(i)) && fixed.l(i) < fixed.u(i)) {
      fixed.l(i) = fixed.u(i) = fixed.A.row(i).dot(known.x_star) + 0.1;
      break;
    }
  }
  fixed.lb(7) = fixed.ub(7) = known.x_star(7) - 0.05;
  pair.solveBoth(fixed, "new equality-like row and bound", 2);
  pair.solveBoth(known.problem, "back to the base", 3);
  EXPECT_EQ(pair.hot.startCounts().hot, 3);
}

// Infeasible problems in the sequence: the hotstart fails, the cold solve
// reports the infeasibility, as the cold backend does; then feasible again.
TEST(ActiveSetQpHotstart, InfeasibleProblemsKeepTheirStatusThroughTheFallback) {
  std::mt19937 rng(36);
  const test::KnownQp known = test::randomKnownQp(rng, spec(30, 3, 30, true, 0.5));
  Pair pair;
  pair.solveBoth(known.problem, "feasible", 0);
  QpProblem crossed = known.problem;  // Row 0 against its own negative.
  crossed.A.row(1) = -crossed.A.row(0);
  crossed.l(0) = 1.0;
  crossed.u(0) = kInf;
  crossed.l(1) = 0.0;  // -a0 x >= 0 with a0 x >= 1
  crossed.u(1) = kInf;
  pair.solveBoth(crossed, "infeasible rows", 1);
  EXPECT_EQ(pair.hot_result.status, QpStatus::Infeasible);
  pair.solveBoth(known.problem, "feasible again", 2);
  QpProblem bounds = known.problem;  // Bounds against an equality, same matrices.
  bounds.lb.setConstant(-1e-3);
  bounds.ub.setConstant(1e-3);
  bounds.b_eq.setConstant(100.0);
  pair.solveBoth(bounds, "bounds against the equalities", 3);
  EXPECT_EQ(pair.hot_result.status, QpStatus::Infeasible);
  pair.solveBoth(known.problem, "feasible again", 4);
  EXPECT_GE(pair.hot.startCounts().fallbacks, 1);
  EXPECT_EQ(pair.hot_result.status, QpStatus::Optimal);
}

// The iteration limit reached in the hotstart falls back to the cold solve,
// which reaches it too: the status is the cold one.
TEST(ActiveSetQpHotstart, IterationLimitFallsBack) {
  std::mt19937 rng(37);
  QpProblem p = test::randomKnownQp(rng, spec(60, 5, 60, true, 0.6)).problem;
  Pair pair;
  pair.solveBoth(p, "base", 0);
  pair.hot.options.max_iterations = pair.cold.options.max_iterations = 3;
  perturb(p, rng, 1.0);
  pair.solveBoth(p, "iteration limit", 1);
  EXPECT_EQ(pair.hot_result.status, QpStatus::IterationLimit);
  EXPECT_EQ(pair.hot.startCounts().fallbacks, 1);
  pair.hot.options.max_iterations = pair.cold.options.max_iterations = 1000;
  pair.solveBoth(p, "after the limit", 2);  // Nothing kept after a failure: cold.
  EXPECT_EQ(pair.hot.startCounts().cold, 2);
}

// Degenerate: duplicated active rows and a row that is a sum of two others,
// all active at x*; then neighbours of it.
TEST(ActiveSetQpHotstart, DegenerateProblemsKeepTheirStatus) {
  std::mt19937 rng(38);
  test::KnownQp known = test::randomKnownQp(rng, spec(30, 2, 30, false, 0.5));
  QpProblem& p = known.problem;
  std::vector<int> active_rows;
  for (int i = 0; i < 30; ++i)
    if (std::abs(p.A.row(i).dot(known.x_star) - p.l(i)) < 1e-12 && p.l(i) < p.u(i)) active_rows.push_back(i);
  ASSERT_GE(active_rows.size(), 3u);
  for (int i = 0, done = 0; i < 30 && done < 2; ++i) {
    if (std::find(active_rows.begin(), active_rows.end(), i) != active_rows.end()) continue;
    p.A.row(i) = done == 0 ? Eigen::RowVectorXd(p.A.row(active_rows[0]))
                           : Eigen::RowVectorXd(p.A.row(active_rows[1]) + p.A.row(active_rows[2]));
    p.l(i) = p.A.row(i).dot(known.x_star);
    p.u(i) = kInf;
    ++done;
  }
  Pair pair;
  for (int k = 0; k < 10; ++k) {
    pair.solveBoth(p, "degenerate", k);
    EXPECT_EQ(pair.hot_result.status, QpStatus::Optimal) << k;
    p.g += 1e-3 * Eigen::VectorXd::Random(30);
  }
}

// Warm start off: always cold; clearWarmStart(): the next solve is cold.
TEST(ActiveSetQpHotstart, SwitchesAndCounters) {
  std::mt19937 rng(39);
  const QpProblem p = test::randomKnownQp(rng, kSpecs[0]).problem;
  ActiveSetQp qp;
  QpResult result;
  qp.solve(p, result);
  qp.solve(p, result);
  qp.clearWarmStart();
  qp.solve(p, result);
  qp.warm_start = false;
  qp.solve(p, result);
  EXPECT_EQ(qp.startCounts().cold, 3);
  EXPECT_EQ(qp.startCounts().hot, 1);
  EXPECT_EQ(qp.startCounts().fallbacks, 0);
}

}  // namespace
}  // namespace hierarch
