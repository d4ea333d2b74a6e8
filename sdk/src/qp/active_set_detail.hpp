#pragma once
// Constants shared by the files of the active-set backend (active_set_*.cpp).
#include <limits>

namespace hierarch::active_set {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A candidate normal counts as linearly dependent on the active normals when
// the part of L^-1 n_p orthogonal to L^-1 N is below this fraction of L^-1 n_p
// (the sine of the angle between them in the H^-1 metric).
constexpr double kDependence = 1e-10;

// A Cholesky pivot below this fraction of the largest diagonal entry of H
// means H is not (numerically) positive definite.
constexpr double kPivot = 1e-13;

// A violated constraint that depends on the active ones is waived (taken as
// satisfied) when its violation is below this multiple of the slack it
// inherits from them (see waiveThreshold()).
constexpr double kWaive = 1e3;

// Rounds of the final refinement on the working set (each followed by a
// re-check of every constraint) before a solve reports Optimal.
constexpr int kMaxRefinements = 2;

// Hot solves between two rebuilds of Q1 and R from the working set's normals
// (bounds the slow drift of factors updated for many calls in a row).
constexpr long kRebuildPeriod = 1000;

// After this many hotstarts in a row found H or A changed (a controller whose
// matrices move every period), the matrices are copied for the comparison only
// every this many solves: the copy is not free on small problems, and a
// return to unchanged matrices is still seen within this many solves.
constexpr long kCopyStreak = 8;

}  // namespace hierarch::active_set
