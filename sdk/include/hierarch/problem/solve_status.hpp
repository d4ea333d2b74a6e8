#pragma once

namespace hierarch {

enum class SolveStatus {
  Optimal,         ///< Solved; the command is the solver's.
  InvalidState,    ///< The state had the wrong size or a non-finite entry.
  Infeasible,      ///< The hard constraints admit no solution.
  IterationLimit,  ///< The QP stopped early.
  NumericalError,  ///< Anything else (a factorisation failed, non-finite output).
  NotConfigured,   ///< No task, or the solver was not set up.
  /// Solved, but the result violates a constraint that this solver does not
  /// enforce (Controller::warnings() lists them); the command is the solver's.
  LimitViolated,
  /// The hard constraints admitted no solution (as Infeasible); the command is
  /// the solver's on them widened by the least amount that makes them
  /// feasible (the `relax` fallback; Command::message names the row that
  /// needed it most).
  Relaxed,
};

/// Whether the command holds the solver's solution of the problem as posed.
inline bool isSolved(SolveStatus s) { return s == SolveStatus::Optimal || s == SolveStatus::LimitViolated; }
/// Whether the command is a solver's solution (of the problem as posed, or relaxed), not the fallback.
inline bool isSolverOutput(SolveStatus s) { return isSolved(s) || s == SolveStatus::Relaxed; }

inline const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return "optimal";
    case SolveStatus::InvalidState: return "invalid-state";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::IterationLimit: return "iteration-limit";
    case SolveStatus::NumericalError: return "numerical-error";
    case SolveStatus::NotConfigured: return "not-configured";
    case SolveStatus::LimitViolated: return "limit-violated";
    case SolveStatus::Relaxed: return "relaxed";
  }
  return "?";
}

}  // namespace hierarch
