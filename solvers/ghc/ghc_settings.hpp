#pragma once
// The solver-node keys shared by `ghc` and `ghc-quasistatic`: regularization
// (w_r, default 1e-6), wrench_regularization (the contact wrenches' part of
// it, default w_r), epsilon (the Gram-Schmidt tolerance, default 1e-9),
// levels (the controller's) and an optional alpha matrix. Each is checked
// with the config's file:line.
#include <Eigen/Core>

#include "hierarch/config/config_node.hpp"
#include "priority_matrix.hpp"

namespace hierarch::ghc {

struct Settings {
  double regularization = 1e-6, wrench_regularization = 1e-6, epsilon = 1e-9;
  Eigen::MatrixXd alpha;  ///< the configured alpha matrix, empty without one
};

inline Settings readSettings(const ConfigNode& config) {
  Settings s;
  s.regularization = config.get<double>("regularization", 1e-6);
  if (!(s.regularization > 0.0))
    config.failAt("regularization", "must be positive (it keeps the QP strictly convex)");
  s.wrench_regularization = config.get<double>("wrench_regularization", s.regularization);
  if (!(s.wrench_regularization > 0.0)) config.failAt("wrench_regularization", "must be positive");
  s.epsilon = config.get<double>("epsilon", 1e-9);
  if (!(s.epsilon > 0.0)) config.failAt("epsilon", "must be positive");
  if (config.has("alpha")) s.alpha = readAlpha(config);
  return s;
}

}  // namespace hierarch::ghc
