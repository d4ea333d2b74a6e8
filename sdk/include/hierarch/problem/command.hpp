#pragma once
#include <string>
#include <vector>

#include "hierarch/problem/solve_status.hpp"
#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch {

struct TaskReport {
  std::string name;
  int level = 0;
  double residual = 0.0;  ///< |A x - b| of the task's rows at the solution.
  double error = 0.0;     ///< |e|: reference minus current, task space.
  /// The residual of the task's own term in the solver's objective: equal to
  /// `residual` except for GHC, where it is |J_k qdd'_k + Jdot_k v - xdd*_k|
  /// on the task's own acceleration variable qdd'_k (see docs/solvers.md).
  double objective_residual = 0.0;
};

/// Why a step could not be solved as posed: the hard inequality row that
/// needed the largest widening (ElasticRelaxation), and the level.
struct FailureCause {
  int constraint = -1;  ///< Index in the controller's constraints; -1: not an inequality (or not infeasible)
  int row = -1;         ///< Inequality row of that constraint
  bool lower = true;    ///< Its lower side (l <= a x) was short
  double by = 0.0;      ///< By how much (the row's units)
  int level = -1;       ///< Failed level of a level-by-level solver (hqp); -1 otherwise
};

/// What the controller returns each period. Never holds a non-finite number.
/// Unless isSolverOutput(status), it holds the fallback (docs/config.md,
/// "Command and failure"): tau = gravity compensation of the actuated joints
/// minus `fallback.damping` times their velocity, clipped to the torque
/// bounds (zero when the state itself is invalid), qdd and wrenches zero.
struct Command {
  VectorX tau;       ///< Actuated joint torques.
  VectorX qdd;       ///< nv
  VectorX wrenches;  ///< Contact wrenches in the layout's order.
  std::vector<TaskReport> tasks;
  SolveStatus status = SolveStatus::NotConfigured;
  std::string message;  ///< Why, when status != Optimal.
  FailureCause cause;   ///< Set when the hard constraints were infeasible (status infeasible or relaxed).
  int iterations = 0;
  double solve_time_us = 0.0;
};

}  // namespace hierarch
