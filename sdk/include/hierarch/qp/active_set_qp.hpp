#pragma once
// The built-in QP backend, "active-set": the dual active-set method of
// Goldfarb and Idnani (1983), "A numerically stable dual method for solving
// strictly convex quadratic programs", Math. Programming 27, 1-33.
//
// It starts from the unconstrained minimum x = -H^-1 g (H = L L^T, J = L^-T),
// adds the equalities (exactly, never dropped), then repeatedly the most
// violated inequality, taking partial steps (dropping the active inequality
// whose multiplier would turn negative) or full steps (adding the constraint).
// The QR factorisation L^-1 N = Q1 R of the active normals N is kept in the
// range space of the active set (Q1 and R only, n x q and q x q), grown by
// Gram-Schmidt and shrunk with Givens rotations; an iteration costs O(n q). Every iterate is dual
// feasible; the first primal feasible iterate is the optimum, and a violated
// constraint that admits no step proves the problem infeasible.
//
// H must be positive definite (InvalidInput otherwise). Rows l <= A x <= u and
// bounds lb <= x <= ub are one-sided constraints (infinite sides skipped); a
// row with l == u or a bound with lb == ub is an equality. Bounds never build a
// dense identity: their normals are unit vectors, J^T e_j is a row of J.
//
// Real-time safe: after reserve(n, n_eq, n_in), solve() does not allocate for
// problems up to those sizes, provided `result` is reused (result.x already of
// size n; on failures the message is written into result.message's existing
// capacity when it suffices). A bigger problem reserves lazily (and allocates
// once).
#include <vector>

#include "hierarch/qp/qp_backend.hpp"

namespace hierarch {

class ActiveSetQp : public QpBackend {
 public:
  ActiveSetQp() = default;

  const char* name() const override { return "active-set"; }
  void reserve(int n, int n_eq, int n_in) override;
  QpStatus solve(const QpProblem& problem, QpResult& result) override;
  bool realTimeSafe() const override { return true; }

  /// Warm start: the inequalities active at the end of the previous optimal
  /// solve of a problem with the same (n, n_eq, n_in) are tried first, most
  /// violated first, before the scan over all constraints. Any violated
  /// constraint may enter in the dual method, so the result does not depend on
  /// it; only the number of iterations does.
  bool warm_start = true;
  /// Forgets the remembered active set (the next solve starts cold).
  void clearWarmStart() { warm_count_ = 0; }

  /// Constraint identifiers, as used by activeSet():
  ///   [0, n_eq)                    equality rows of A_eq,
  ///   n_eq + 2 i, n_eq + 2 i + 1   lower (l_i <= a_i x) and upper side of row i,
  ///   n_eq + 2 n_in + 2 j (+1)     lower (lb_j <= x_j) and upper bound of x_j.
  /// The active set at the end of the last solve (allocates: for diagnostics).
  std::vector<int> activeSet() const;

 private:
  enum class AddOutcome { Added, Dependent, Waived, Infeasible, IterationLimit };

  // Per-solve view of the problem.
  bool isEqualityLike(int id) const;
  double rhs(int id) const;
  double normalNorm(int id) const;
  double slack(int id) const;
  double violationThreshold(int id) const;
  double waiveThreshold(int id) const;
  double computeD(int id);
  void solveLower(Eigen::VectorXd& b, int from) const;
  void solveUpper(Eigen::VectorXd& w) const;
  AddOutcome addConstraint(int id, bool equality);
  void appendToFactorisation(int id, bool equality, double w_norm);
  void dropFromFactorisation(int position);
  int mostViolated(bool warm_only);
  bool factorise();
  double profileObjective(const Eigen::VectorXd& x) const;

  // Capacities set by reserve().
  int cap_n_ = -1, cap_eq_ = -1, cap_in_ = -1;

  // Workspaces (sized by reserve(); only the leading parts are used).
  Eigen::MatrixXd U_;  // Cholesky factor, H = U^T U (upper triangle).
  Eigen::MatrixXd Q_;  // Q1: orthonormal basis of L^-1 N, the first q columns used.
  Eigen::MatrixXd R_;  // Upper triangular, q x q used.
  Eigen::VectorXd d_, z_, r_, u_, np_, w_, ax_, norm_eq_, norm_in_;
  Eigen::VectorXd gc_, gs_;  // Givens cosines and sines of one update.
  std::vector<int> active_;
  std::vector<char> active_is_eq_;
  std::vector<char> is_active_;  // Per constraint id: 1 active, 2 waived (see waiveThreshold()).
  std::vector<int> first_;       // Profile of H: first non-zero row of each column.
  std::vector<int> warm_;
  int warm_count_ = 0, warm_n_ = -1, warm_eq_ = -1, warm_in_ = -1;

  // The solve in progress.
  const QpProblem* p_ = nullptr;
  Eigen::VectorXd* x_ = nullptr;
  int n_ = 0, n_eq_ = 0, n_in_ = 0, q_ = 0, iterations_ = 0;
  bool has_bounds_ = false;
  double tol_ = 1e-9;
};

}  // namespace hierarch
