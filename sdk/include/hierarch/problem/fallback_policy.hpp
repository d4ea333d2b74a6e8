#pragma once
// What the Controller commands when a step cannot be solved as posed
// (docs/config.md, "Command and failure"), read from the configuration's
// optional `fallback:` node:
//   fallback: {type: relax, damping: 2.0}
// - relax (default): an infeasible step is solved again by the same solver
//   with the hard inequalities widened by the least amount that makes them
//   feasible (ElasticRelaxation); status `relaxed`. When that fails too, and
//   for every other failure, damped gravity compensation.
// - damped-gravity: tau = g(q) - damping qdot on the actuated joints, clipped
//   to the torque bounds the constraints hold; status names the failure.
#include "hierarch/config/config_node.hpp"

namespace hierarch {

struct FallbackPolicy {
  enum class Mode { Relax, DampedGravity };
  Mode mode = Mode::Relax;
  double damping = 0.0;  ///< N m s/rad (N s/m), >= 0

  /// Reads `fallback` of a controller configuration (defaults when absent);
  /// ConfigError naming file:line for a bad type or damping, and for the
  /// former top-level `fallback_damping` (with the rewrite).
  static FallbackPolicy read(const ConfigNode& config);
};

}  // namespace hierarch
