#pragma once
// Internal to the built-in backends: validateQpProblem() without the checks of
// the matrices, for a backend that knows them valid (kept out of the public,
// plugin-facing qp_problem.hpp).
#include "hierarch/qp/qp_problem.hpp"

namespace hierarch {

/// validateQpProblem() without the checks of H, A_eq and A (finite, H
/// symmetric), for a backend that knows them bitwise equal to matrices that
/// passed it (a hotstart's kept copies): the sizes, g, b_eq, the sides.
/// Defined in qp_problem.cpp.
bool validateQpVectors(const QpProblem& problem, QpResult& result);

}  // namespace hierarch
