#include "hierarch/problem/constraint.hpp"

#include <cstdio>
#include <limits>

namespace hierarch {

void Constraint::resize(int num_equalities, int num_inequalities, int num_variables) {
  const double inf = std::numeric_limits<double>::infinity();
  A_eq_ = MatrixX::Zero(num_equalities, num_variables);
  b_eq_ = VectorX::Zero(num_equalities);
  A_in_ = MatrixX::Zero(num_inequalities, num_variables);
  lower_ = VectorX::Constant(num_inequalities, -inf);
  upper_ = VectorX::Constant(num_inequalities, inf);
}

void Constraint::describeInequality(int row, char* text, std::size_t size) const {
  std::snprintf(text, size, "row %d", row);
}

}  // namespace hierarch
