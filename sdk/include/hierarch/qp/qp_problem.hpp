#pragma once
// A dense convex quadratic programme
//   minimise   1/2 x^T H x + g^T x
//   subject to A_eq x = b_eq,   l <= A x <= u,   lb <= x <= ub
// Infinite entries of l, u, lb, ub mean "no bound". H must be symmetric
// positive semi-definite (the built-in active-set backend needs it definite).
#include <Eigen/Core>
#include <string>

namespace hierarch {

struct QpProblem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A_eq;
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd A;
  Eigen::VectorXd l, u;
  Eigen::VectorXd lb, ub;

  int numVariables() const { return static_cast<int>(g.size()); }
  int numEqualities() const { return static_cast<int>(b_eq.size()); }
  int numInequalities() const { return static_cast<int>(l.size()); }

  /// Sizes every member (zero H, g, A's and b_eq; l, lb = -inf; u, ub = +inf).
  void resize(int n, int n_eq, int n_in);
};

enum class QpStatus {
  Optimal,
  Infeasible,      ///< No x satisfies the constraints (detected, not guessed).
  IterationLimit,  ///< Stopped before optimality; x is the last iterate.
  InvalidInput,    ///< Wrong dimensions, non-finite data, or H not convex.
  NumericalError,  ///< The backend failed for another reason (see QpResult::message).
};

const char* toString(QpStatus status);

struct QpResult {
  Eigen::VectorXd x;
  QpStatus status = QpStatus::InvalidInput;
  int iterations = 0;
  double objective = 0.0;
  std::string message;  ///< Empty on success; what went wrong otherwise.
};

struct QpOptions {
  int max_iterations = 1000;
  double tolerance = 1e-9;  ///< Feasibility and optimality tolerance.
};

/// Checks a problem before a backend solves it: sizes (H n x n, g n, A_eq
/// n_eq x n, A n_in x n, l and u n_in, lb and ub n or both empty = no bounds),
/// no NaN anywhere, H, g, A_eq, b_eq, A finite, no l = +inf or u = -inf, H
/// symmetric. Returns false when the problem must not be solved and then fills
/// `result` (x = zeros of size g.size(), status InvalidInput, or Infeasible for
/// crossed bounds l > u or lb > ub, and a message). Does not allocate when it
/// returns true.
bool validateQpProblem(const QpProblem& problem, QpResult& result);

/// 1/2 x^T H x + g^T x (allocation-free).
double qpObjective(const QpProblem& problem, const Eigen::VectorXd& x);

/// Largest violation of any constraint at x, each one scaled as the backends
/// test it: for a constraint n^T x >= b the violation is
/// max(0, b - n^T x) / max(1, |n| + |b|) (equalities: |n^T x - b| / max(1, |n| + |b|)).
/// A point is feasible when this is <= the tolerance.
double qpConstraintViolation(const QpProblem& problem, const Eigen::VectorXd& x);

}  // namespace hierarch
