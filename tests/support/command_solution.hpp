#pragma once
// A Command's solution stacked as the solvers' x = [q'' | tau | w] (tests that
// compare two solves of one problem).
#include "hierarch/problem/controller.hpp"

namespace hierarch::test {

inline VectorX stackedSolution(const Command& c) {
  VectorX x(c.qdd.size() + c.tau.size() + c.wrenches.size());
  x << c.qdd, c.tau, c.wrenches;
  return x;
}

}  // namespace hierarch::test
