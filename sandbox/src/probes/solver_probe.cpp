#include "hierarch/sandbox/probes/solver_probe.hpp"

#include <algorithm>

namespace hierarch::sandbox {

SolverProbe::SolverProbe(SimulationLog& log)
    : iterations_col_(log.addColumn("qp_iterations")),
      time_col_(log.addColumn("step_time_us")),
      status_col_(log.addColumn("status_ok")) {}

void SolverProbe::recordInstant(const ProbeInstant& now, double* row) {
  const Command& cmd = *now.command;
  ++steps_;
  time_sum_ += now.solve_time_us;
  time_max_ = std::max(time_max_, now.solve_time_us);
  // A failure (rare) may allocate its message.
  if (cmd.status != SolveStatus::Optimal && failed_steps_++ == 0)
    first_failure_ = "t = " + std::to_string(now.t) + " s: " + toString(cmd.status) + ": " + cmd.message;
  row[iterations_col_] = cmd.iterations;
  row[time_col_] = now.solve_time_us;
  row[status_col_] = cmd.status == SolveStatus::Optimal ? 1.0 : 0.0;
}

void SolverProbe::finish(SimulationLog&, RunMetrics& m) {
  m.mean_step_time_us = steps_ > 0 ? time_sum_ / steps_ : 0.0;
  m.max_step_time_us = time_max_;
}

}  // namespace hierarch::sandbox
