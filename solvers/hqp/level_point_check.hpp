#pragma once
// hqp's check of a level QP's "optimal" point before it moves x (finishStep():
// a point outside the level's inequalities by more than a scaled 1e-4 is
// refused). The same decision as qpConstraintViolation(p, z) > limit, with the
// rows' products A z made by one column-major product (the row-by-row strided
// dot products were most of the check's cost) and a row's norm read only when
// its violation could exceed the limit (the scaled violation is at most
// v / max(1, |b|)). Stops at the first violation found. Allocation-free
// (az: at least as many entries as p has rows).
#include <algorithm>
#include <cmath>

#include "hierarch/qp/qp_problem.hpp"

namespace hierarch::solvers {

/// True when some constraint of p is violated at z by more than `limit`,
/// scaled as qpConstraintViolation() scales it.
inline bool violatesBeyond(const QpProblem& p, const Eigen::VectorXd& z, double limit, Eigen::VectorXd& az) {
  if (p.b_eq.size() > 0) return qpConstraintViolation(p, z) > limit;  // (hqp's levels have none)
  const auto beyond = [limit](double violation, double rhs, auto&& normal) {
    if (!(violation / std::max(1.0, std::abs(rhs)) > limit)) return false;
    return violation / std::max(1.0, normal() + std::abs(rhs)) > limit;
  };
  const Eigen::Index m = p.l.size();
  if (m > 0) {
    auto ax = az.head(m);
    ax.noalias() = p.A * z;
    for (Eigen::Index i = 0; i < m; ++i) {
      const auto norm = [&] { return p.A.row(i).norm(); };
      if (std::isfinite(p.l(i)) && beyond(std::max(0.0, p.l(i) - ax(i)), p.l(i), norm)) return true;
      if (std::isfinite(p.u(i)) && beyond(std::max(0.0, ax(i) - p.u(i)), p.u(i), norm)) return true;
    }
  }
  const auto unit = [] { return 1.0; };
  for (Eigen::Index j = 0; j < p.lb.size() && j < z.size(); ++j) {
    if (std::isfinite(p.lb(j)) && beyond(std::max(0.0, p.lb(j) - z(j)), p.lb(j), unit)) return true;
    if (std::isfinite(p.ub(j)) && beyond(std::max(0.0, z(j) - p.ub(j)), p.ub(j), unit)) return true;
  }
  return false;
}

}  // namespace hierarch::solvers
