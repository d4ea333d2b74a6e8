#pragma once
// The options every QP backend shares, read from a `qp` YAML node.
#include "hierarch/config/config_node.hpp"
#include "hierarch/qp/qp_problem.hpp"

namespace hierarch {

/// The largest `max_iterations` a configuration may ask for (docs/qp.md).
constexpr int kMaxQpIterations = 100000;

/// Reads `max_iterations` (1 .. kMaxQpIterations) and `tolerance` (> 0) into options, keeping
/// the given values as defaults; errors name file, line and key. Does not
/// check for unknown keys: the backend reads its own keys first.
void readQpOptions(const ConfigNode& node, QpOptions& options);

}  // namespace hierarch
