#include "hierarch/qp/qp_problem.hpp"
#include "qp_vector_validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace hierarch {

void QpProblem::resize(int n, int n_eq, int n_in) {
  const double inf = std::numeric_limits<double>::infinity();
  H.setZero(n, n);
  g.setZero(n);
  A_eq.setZero(n_eq, n);
  b_eq.setZero(n_eq);
  A.setZero(n_in, n);
  l.setConstant(n_in, -inf);
  u.setConstant(n_in, inf);
  lb.setConstant(n, -inf);
  ub.setConstant(n, inf);
}

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Optimal:
      return "optimal";
    case QpStatus::Infeasible:
      return "infeasible";
    case QpStatus::IterationLimit:
      return "iteration-limit";
    case QpStatus::InvalidInput:
      return "invalid-input";
    case QpStatus::NumericalError:
      return "numerical-error";
  }
  return "unknown";
}

namespace {

template <typename Derived>
bool allFinite(const Eigen::DenseBase<Derived>& m) {
  // x - x is 0 for a finite x and NaN otherwise; a sum of them is a
  // vectorised reduction (Eigen's allFinite() is a scalar loop here).
  if (m.size() == 0) return true;
  return !std::isnan((m.derived().array() - m.derived().array()).sum());
}

template <typename Derived>
bool anyNan(const Eigen::DenseBase<Derived>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (std::isnan(m(i))) return true;
  return false;
}

bool fail(QpResult& result, Eigen::Index n, QpStatus status, std::string message) {
  result.x.setZero(std::max<Eigen::Index>(n, 0));
  result.status = status;
  result.iterations = 0;
  result.objective = 0.0;
  result.message = std::move(message);
  return false;
}

std::string dims(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

// Whether |H(i, j) - H(j, i)| <= tolerance everywhere; (i, j) of the first
// pair that is not. Tile by tile (vectorised block differences), so that the
// column-major reads of one tile and the transposed reads of its mirror stay
// in cache; a tile pair that fails is then searched entry by entry.
bool isSymmetric(const Eigen::MatrixXd& H, double tolerance, Eigen::Index& bad_i, Eigen::Index& bad_j) {
  constexpr Eigen::Index kTile = 32;
  const Eigen::Index n = H.rows();
  for (Eigen::Index tj = 0; tj < n; tj += kTile)
    for (Eigen::Index ti = tj; ti < n; ti += kTile) {
      const Eigen::Index rows = std::min(kTile, n - ti), cols = std::min(kTile, n - tj);
      const auto lower = H.block(ti, tj, rows, cols);
      const auto upper = H.block(tj, ti, cols, rows);
      if ((lower - upper.transpose()).cwiseAbs().maxCoeff() <= tolerance) continue;
      for (Eigen::Index j = 0; j < cols; ++j)
        for (Eigen::Index i = 0; i < rows; ++i)
          if (std::abs(lower(i, j) - upper(j, i)) > tolerance) {
            bad_i = ti + i;
            bad_j = tj + j;
            return false;
          }
    }
  return true;
}

}  // namespace

namespace {

// The sizes (validateQpProblem()'s first checks).
bool validShapes(const QpProblem& p, QpResult& result) {
  const Eigen::Index n = p.g.size();
  const Eigen::Index n_eq = p.b_eq.size();
  const Eigen::Index n_in = p.l.size();
  const auto invalid = [&](const std::string& what) { return fail(result, n, QpStatus::InvalidInput, what); };
  if (p.H.rows() != n || p.H.cols() != n)
    return invalid("H is " + dims(p.H.rows(), p.H.cols()) + ", expected " + dims(n, n) + " (n = size of g)");
  if (p.A_eq.rows() != n_eq || (p.A_eq.cols() != n && n_eq > 0))
    return invalid("A_eq is " + dims(p.A_eq.rows(), p.A_eq.cols()) + ", expected " + dims(n_eq, n));
  if (p.A.rows() != n_in || (p.A.cols() != n && n_in > 0))
    return invalid("A is " + dims(p.A.rows(), p.A.cols()) + ", expected " + dims(n_in, n) + " (rows = size of l)");
  if (p.u.size() != n_in)
    return invalid("u has " + std::to_string(p.u.size()) + " entries, l has " + std::to_string(n_in));
  const bool has_bounds = p.lb.size() != 0 || p.ub.size() != 0;
  if (has_bounds && (p.lb.size() != n || p.ub.size() != n))
    return invalid("lb and ub have " + std::to_string(p.lb.size()) + " and " + std::to_string(p.ub.size()) +
                   " entries, expected " + std::to_string(n) + " (or both empty)");
  return true;
}

// No l = +inf or u = -inf, no crossed bounds (validateQpProblem()'s last checks).
bool validSides(const QpProblem& p, QpResult& result) {
  const Eigen::Index n = p.g.size();
  const Eigen::Index n_in = p.l.size();
  const auto invalid = [&](const std::string& what) { return fail(result, n, QpStatus::InvalidInput, what); };
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n_in; ++i) {
    if (p.l(i) == inf || p.u(i) == -inf)
      return invalid("row " + std::to_string(i) + " has l = +inf or u = -inf");
    if (p.l(i) > p.u(i))
      return fail(result, n, QpStatus::Infeasible,
                  "row " + std::to_string(i) + " has l > u (" + std::to_string(p.l(i)) + " > " +
                      std::to_string(p.u(i)) + ")");
  }
  if (p.lb.size() != 0) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (p.lb(j) == inf || p.ub(j) == -inf)
        return invalid("variable " + std::to_string(j) + " has lb = +inf or ub = -inf");
      if (p.lb(j) > p.ub(j))
        return fail(result, n, QpStatus::Infeasible,
                    "variable " + std::to_string(j) + " has lb > ub (" + std::to_string(p.lb(j)) + " > " +
                        std::to_string(p.ub(j)) + ")");
    }
  }
  return true;
}

}  // namespace

bool validateQpProblem(const QpProblem& p, QpResult& result) {
  if (!validShapes(p, result)) return false;
  const Eigen::Index n = p.g.size();
  const Eigen::Index n_eq = p.b_eq.size();
  const Eigen::Index n_in = p.l.size();
  const auto invalid = [&](const std::string& what) { return fail(result, n, QpStatus::InvalidInput, what); };
  if (!allFinite(p.H)) return invalid("H has a non-finite entry");
  if (!allFinite(p.g)) return invalid("g has a non-finite entry");
  if (n_eq > 0 && !allFinite(p.A_eq)) return invalid("A_eq has a non-finite entry");
  if (!allFinite(p.b_eq)) return invalid("b_eq has a non-finite entry");
  if (n_in > 0 && !allFinite(p.A)) return invalid("A has a non-finite entry");
  if (anyNan(p.l) || anyNan(p.u)) return invalid("l or u has a NaN entry");
  if (anyNan(p.lb) || anyNan(p.ub)) return invalid("lb or ub has a NaN entry");

  const double h_scale = n > 0 ? p.H.cwiseAbs().maxCoeff() : 0.0;
  Eigen::Index asym_i = -1, asym_j = -1;
  if (!isSymmetric(p.H, 1e-10 * std::max(1.0, h_scale), asym_i, asym_j))
    return invalid("H is not symmetric: H(" + std::to_string(asym_i) + "," + std::to_string(asym_j) + ") != H(" +
                   std::to_string(asym_j) + "," + std::to_string(asym_i) + ")");
  return validSides(p, result);
}

bool validateQpVectors(const QpProblem& p, QpResult& result) {
  if (!validShapes(p, result)) return false;
  const auto invalid = [&](const std::string& what) { return fail(result, p.g.size(), QpStatus::InvalidInput, what); };
  if (!allFinite(p.g)) return invalid("g has a non-finite entry");
  if (!allFinite(p.b_eq)) return invalid("b_eq has a non-finite entry");
  if (anyNan(p.l) || anyNan(p.u)) return invalid("l or u has a NaN entry");
  if (anyNan(p.lb) || anyNan(p.ub)) return invalid("lb or ub has a NaN entry");
  return validSides(p, result);
}

double qpObjective(const QpProblem& p, const Eigen::VectorXd& x) {
  double value = 0.0;
  for (Eigen::Index j = 0; j < x.size(); ++j) value += x(j) * (0.5 * p.H.col(j).dot(x) + p.g(j));
  return value;
}

// A constraint's norm |n| is read only when its violation could raise the
// maximum: scaled(v, |n|, b) <= v / max(1, |b|), so a satisfied constraint
// (v = 0) or one below the worst so far needs no norm (the strided row norms
// were most of the cost). The value is the same as with every norm computed.
double qpConstraintViolation(const QpProblem& p, const Eigen::VectorXd& x) {
  double worst = 0.0;
  const auto consider = [&worst](double violation, double rhs, auto&& normal) {
    if (!(violation / std::max(1.0, std::abs(rhs)) > worst)) return;
    worst = std::max(worst, violation / std::max(1.0, normal() + std::abs(rhs)));
  };
  for (Eigen::Index i = 0; i < p.b_eq.size(); ++i) {
    const double ax = p.A_eq.row(i).dot(x);
    consider(std::abs(ax - p.b_eq(i)), p.b_eq(i), [&] { return p.A_eq.row(i).norm(); });
  }
  for (Eigen::Index i = 0; i < p.l.size(); ++i) {
    const double ax = p.A.row(i).dot(x);
    const auto norm = [&] { return p.A.row(i).norm(); };
    if (std::isfinite(p.l(i))) consider(std::max(0.0, p.l(i) - ax), p.l(i), norm);
    if (std::isfinite(p.u(i))) consider(std::max(0.0, ax - p.u(i)), p.u(i), norm);
  }
  const auto unit = [] { return 1.0; };
  for (Eigen::Index j = 0; j < p.lb.size() && j < x.size(); ++j) {
    if (std::isfinite(p.lb(j))) consider(std::max(0.0, p.lb(j) - x(j)), p.lb(j), unit);
    if (std::isfinite(p.ub(j))) consider(std::max(0.0, x(j) - p.ub(j)), p.ub(j), unit);
  }
  return worst;
}

}  // namespace hierarch
