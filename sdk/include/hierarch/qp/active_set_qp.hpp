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
// Hotstart: see warm_start below and docs/qp.md. Every solve ends with one step
// of iterative refinement of x on the KKT system of the working set (with the
// factors at hand), then re-checks the constraints.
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

  /// Hotstart (docs/qp.md, "Hotstart"). After an Optimal solve the backend
  /// keeps the Cholesky factor of H, the working set and its factors Q1, R.
  /// The next solve of a problem with the same sizes starts from them:
  ///  - H, A_eq and A bitwise equal to the kept ones (only g, b_eq, l, u, lb,
  ///    ub changed): nothing is refactorised;
  ///  - otherwise H is refactorised and the working set re-added in one block.
  /// The point of the working set is computed from the factors, wrong-signed
  /// multipliers are dropped, and the dual iterations continue from there.
  /// Any failure falls back to the cold solve, so the result is the cold
  /// solve's optimum (to roundoff) whatever was kept.
  bool warm_start = true;
  /// Forgets the kept factors and working set (the next solve starts cold).
  void clearWarmStart() { kept_ = false; }

  /// How H is factorised. Profile: on H's skyline (fastest for block or banded
  /// H); Dense: Eigen's blocked dense Cholesky (fastest for small or full H);
  /// Automatic: the cheaper by H's profile (see factorise()).
  enum class Factorisation { Automatic, Profile, Dense };
  Factorisation factorisation = Factorisation::Automatic;

  /// When H or A changed and the kept working set nearly fills the variables
  /// (a cost model: q near n), the kept working set is first checked on its
  /// null space (Householder QR of its normals, the reduced Hessian): its
  /// point is taken when it is optimal (every multiplier of an inequality
  /// >= 0, every other constraint satisfied), else the hotstart goes on as
  /// without the check. docs/qp.md, "Hotstart".
  bool null_space_check = true;

  /// How the solves started, since construction (diagnostics, tests, benchmarks).
  struct StartCounts {
    long cold = 0;          ///< From scratch (nothing kept, warm_start off, or sizes changed).
    long hot = 0;           ///< From the kept factors, H and A unchanged.
    long refactorised = 0;  ///< From the kept working set, H or A changed.
    long fallbacks = 0;     ///< Hot or refactorised starts that failed and were solved cold.
    long null_space = 0;    ///< Hot or refactorised starts taken by the null-space check.
    long null_space_refused = 0;  ///< Null-space checks whose point was not optimal (the hotstart went on).
  };
  const StartCounts& startCounts() const { return counts_; }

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
  double activeResidual(bool ax_current);
  void activeSlacks(Eigen::VectorXd& out, bool ax_current);

  // Steps of the dual method (active_set_qp.cpp).
  double computeD(int id);
  double projectOut();
  int loadNormal(int id, Eigen::VectorXd& v) const;
  void solveLower(Eigen::VectorXd& b, int from) const;
  void solveUpper(Eigen::VectorXd& w) const;
  void solveR(Eigen::VectorXd& v) const;
  void solveRTransposed(Eigen::VectorXd& v) const;
  AddOutcome addConstraint(int id, bool equality);
  void appendToFactorisation(int id, bool equality, double w_norm);
  void dropFromFactorisation(int position);
  int mostViolated();
  double profileObjective(const Eigen::VectorXd& x) const;
  void computeNorms();
  QpStatus solveCold(QpResult& result);
  QpStatus addEqualities(QpResult& result);
  QpStatus iterate(QpResult& result);
  QpStatus finish(QpResult& result, QpStatus status, const char* message);

  // Factorisation of H (active_set_factorisation.cpp).
  bool factorise();
  bool factoriseProfile(double min_pivot);
  bool factoriseDense(double min_pivot);

  // Hotstart (active_set_hotstart.cpp).
  bool canHotstart() const;
  bool solveHot(QpResult& result, QpStatus& status);
  bool matchesKeptMatrices(const QpProblem& problem) const;
  void keepMatrices();
  void rebuildWorkingSet();
  void refreshWorkingSet();
  void pointFromWorkingSet();
  bool equalitiesHold() const;

  // Null-space check of the kept working set (active_set_null_space_check.cpp).
  int coupledVariables() const;
  bool chooseNullSpaceCheck();  // sets coupled_; true when the check is the cheaper
  bool factoriseOnNullSpace();
  template <typename Vector>
  void applyQ(Vector&& v) const;
  void applyQTransposed(Eigen::VectorXd& v) const;
  bool solveOnNullSpace(QpResult& result);
  bool checkOnNullSpace(QpResult& result, QpStatus& status);

  // Final projection onto the working set (active_set_refinement.cpp).
  void profileProduct(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  void subtractActiveNormals(const Eigen::VectorXd& u, Eigen::VectorXd& v);
  bool refineOnWorkingSet(bool ax_current);

  // Capacities set by reserve().
  int cap_n_ = -1, cap_eq_ = -1, cap_in_ = -1;

  // Workspaces (sized by reserve(); only the leading parts are used).
  Eigen::MatrixXd U_;  // Cholesky factor, H = U^T U (upper triangle).
  Eigen::MatrixXd Q_;  // Q1: orthonormal basis of L^-1 N, the first q columns used.
  Eigen::MatrixXd R_;  // Upper triangular, q x q used.
  Eigen::VectorXd d_, z_, r_, u_, np_, w_, ax_, norm_eq_, norm_in_;
  Eigen::VectorXd gc_, gs_;       // Givens cosines and sines of one update.
  Eigen::VectorXd s_, y_, x_backup_, slack_, eq_work_;  // Hotstart and refinement.
  std::vector<int> active_;
  std::vector<char> active_is_eq_;
  std::vector<char> is_active_;  // Per constraint id: 1 active, 2 waived (see waiveThreshold()).
  std::vector<int> first_;       // Profile of H: first non-zero row of each column.
  double min_pivot_ = 0.0;       // factorise(): the smallest pivot that counts H as positive definite.
  // Null-space check: Householder vectors of N below the diagonal, R above it
  // (its diagonal in r_diag_), beta_ = 2 / |v|^2; Q2 and the reduced
  // Hessian's Cholesky factor (lower triangle).
  Eigen::MatrixXd W_, Q2_, Hr_;
  Eigen::VectorXd beta_, r_diag_;
  int coupled_ = 0;  // the leading variables the check works on (the others are apart)

  // What the hotstart keeps: the matrices U_, Q_, R_ and the working set belong to.
  Eigen::MatrixXd H_kept_, A_eq_kept_, A_kept_;  // Upper triangle of H; A_eq; A.
  bool kept_ = false, kept_bounds_ = false;
  bool same_matrices_ = false;  // this solve's H, A_eq, A are the kept copies (matchesKeptMatrices())
  bool kept_copy_ = false;  // H_kept_ etc. are the matrices U_ was factorised from.
  bool range_current_ = false;       // Q_, R_ are the working set's factors with the current U_.
  bool null_space_current_ = false;  // W_ ... Hr_ are the working set's null-space factors, same matrices.
  long changed_streak_ = 0;  // Hotstarts in a row that found H or A changed.
  int kept_n_ = -1, kept_eq_ = -1, kept_in_ = -1;
  long hot_since_rebuild_ = 0;
  StartCounts counts_;

  // The solve in progress.
  const QpProblem* p_ = nullptr;
  Eigen::VectorXd* x_ = nullptr;
  int n_ = 0, n_eq_ = 0, n_in_ = 0, q_ = 0, iterations_ = 0;
  bool has_bounds_ = false;
  double tol_ = 1e-9;
};

}  // namespace hierarch
