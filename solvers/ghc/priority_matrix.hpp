#pragma once
// The priority matrix alpha of GHC (Liu, Tan & Padois, eq. 7): alpha_ij in
// [0, 1] is the priority of task j with respect to task i. Its sources: strict
// levels, or a full matrix in the solver's YAML node. Shared by `ghc` and
// `ghc-quasistatic`.
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/priorities.hpp"

namespace hierarch::ghc {

/// Reads and checks `alpha: [[...], ...]`: square, entries in [0, 1],
/// alpha_ji = 1 - alpha_ij off the diagonal.
inline Eigen::MatrixXd readAlpha(const ConfigNode& config) {
  const YAML::Node node = config.child("alpha").yaml();
  if (!node.IsSequence() || node.size() == 0) config.failAt("alpha", "expected a square matrix: a list of rows");
  const int n = static_cast<int>(node.size());
  Eigen::MatrixXd alpha(n, n);
  for (int i = 0; i < n; ++i) {
    const YAML::Node row = node[i];
    if (!row.IsSequence() || static_cast<int>(row.size()) != n)
      config.failAt("alpha", "row " + std::to_string(i) + " must have " + std::to_string(n) +
                                 " entries (the matrix is square, one row and column per task)");
    for (int j = 0; j < n; ++j) {
      double a = 0.0;
      try {
        a = row[j].as<double>();
      } catch (const YAML::Exception&) {
        config.failAt("alpha", "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not a number");
      }
      if (!(a >= 0.0 && a <= 1.0))
        config.failAt("alpha", "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") = " + std::to_string(a) +
                                   " is outside [0, 1]");
      alpha(i, j) = a;
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (std::abs(alpha(i, j) + alpha(j, i) - 1.0) > 1e-9)
        config.failAt("alpha", "alpha(" + std::to_string(j) + ", " + std::to_string(i) + ") must be 1 - alpha(" +
                                   std::to_string(i) + ", " + std::to_string(j) + ") (got " +
                                   std::to_string(alpha(i, j)) + " and " + std::to_string(alpha(j, i)) + ")");
  return alpha;
}

/// Alpha from strict levels (GHC convention alpha_ij = priority of task j
/// with respect to task i): 1 when j is in a higher level than i, 0 when in a
/// lower one or in the same level (tasks of one level do not project into
/// each other), alpha_ii = 0 (every task active). A task in no level is
/// treated as the lowest.
inline void alphaFromLevels(const std::vector<int>& level_of_task, Eigen::MatrixXd& alpha) {
  const int nt = static_cast<int>(level_of_task.size());
  alpha.setZero(nt, nt);
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nt; ++j) {
      const int li = level_of_task[i] < 0 ? 1 << 20 : level_of_task[i];
      const int lj = level_of_task[j] < 0 ? 1 << 20 : level_of_task[j];
      alpha(i, j) = (i != j && lj < li) ? 1.0 : 0.0;
    }
}

/// The alpha matrix a solver starts from: the configured `alpha` matrix on
/// the first configuration when one was given (its size checked against the
/// task count, the error at the config's `alpha` key), else strict levels.
inline Eigen::MatrixXd initialAlpha(const Eigen::MatrixXd& configured, bool first_configure, const Priorities& priorities,
                                    int nt, const ConfigNode& config) {
  Eigen::MatrixXd alpha;
  if (first_configure && configured.size() > 0) {
    if (configured.rows() != nt)
      config.failAt("alpha", "is " + std::to_string(configured.rows()) + " x " + std::to_string(configured.rows()) +
                                 " but there are " + std::to_string(nt) +
                                 " tasks (one row and column per task, in the order of `tasks`)");
    return configured;
  }
  std::vector<int> level(nt);
  for (int k = 0; k < nt; ++k) level[k] = priorities.levelOf(k);
  alphaFromLevels(level, alpha);
  return alpha;
}

}  // namespace hierarch::ghc
