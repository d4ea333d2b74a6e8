#pragma once
// Preallocated buffers a Python loop passes to Controller.update_into: the
// command is copied into them (same sizes: no allocation), so that a loop
// that reads out.tau, out.qdd, ... never makes a new object per step.
#include "hierarch/problem/command.hpp"
#include "hierarch/problem/controller.hpp"

namespace hierarch::python {

struct CommandOutput {
  explicit CommandOutput(const Controller& controller);

  VectorX tau, qdd, wrenches;
  VectorX task_errors, task_residuals, task_objective_residuals;  ///< per task, in the controller's order
  SolveStatus status = SolveStatus::NotConfigured;
  int iterations = 0;
  double solve_time_us = 0.0;

  /// Whether the buffers fit this controller (its task list may have changed).
  bool fits(const Controller& controller) const;
  /// Copies a command of a controller the buffers fit. Allocation-free.
  void copyFrom(const Command& command);
};

}  // namespace hierarch::python
