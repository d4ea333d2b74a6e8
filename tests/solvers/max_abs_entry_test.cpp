// maxAbsEntry on empty expressions: the tsid solver on a fixed-base robot
// (no wrench columns) and the hqp solver without equalities take the largest
// entry of empty blocks. Eigen asserts on maxCoeff() of an empty expression
// only when NDEBUG is not defined, so this file undefines it: the test checks
// the empty cases whatever the build type.
#undef NDEBUG
#include <cassert>

#include <gtest/gtest.h>

#include "../../solvers/max_abs_entry.hpp"

namespace hierarch {
namespace {

TEST(MaxAbsEntry, EmptyExpressionsGiveZero) {
  const Eigen::MatrixXd none(0, 0);
  EXPECT_EQ(solvers::maxAbsEntry(none), 0.0);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Constant(4, 3, -2.5);
  EXPECT_EQ(solvers::maxAbsEntry(a.topRows(0)), 0.0);     // 0 x 3: no rows
  EXPECT_EQ(solvers::maxAbsEntry(a.middleCols(1, 0)), 0.0);  // 4 x 0: a fixed base's wrench columns
  const Eigen::VectorXd v = Eigen::VectorXd::Ones(5);
  EXPECT_EQ(solvers::maxAbsEntry(v.head(0) - v.tail(0)), 0.0);
}

TEST(MaxAbsEntry, NonEmptyExpressionsGiveTheLargestMagnitude) {
  Eigen::MatrixXd a(2, 3);
  a << 1.0, -7.5, 2.0,
       3.0, 0.5, -4.0;
  EXPECT_EQ(solvers::maxAbsEntry(a), 7.5);
  EXPECT_EQ(solvers::maxAbsEntry(a.row(1)), 4.0);
  EXPECT_EQ(solvers::maxAbsEntry(a.col(0) - a.col(2)), 7.0);  // (-1, 7)
}

}  // namespace
}  // namespace hierarch
