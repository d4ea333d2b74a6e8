#pragma once
// The largest |entry| of a matrix or vector expression, 0 for an empty one.
// Eigen's maxCoeff() on an empty expression is undefined (an assertion in
// Debug builds): a fixed-base robot has no wrench columns, a problem without
// equalities has no rows, and the solvers must not care.
#include <Eigen/Core>

namespace hierarch::solvers {

template <typename Derived>
double maxAbsEntry(const Eigen::DenseBase<Derived>& x) {
  if (x.size() == 0) return 0.0;
  return static_cast<double>(x.derived().cwiseAbs().maxCoeff());
}

}  // namespace hierarch::solvers
