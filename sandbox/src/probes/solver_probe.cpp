#include "hierarch/sandbox/probes/solver_probe.hpp"

#include <algorithm>
#include <cmath>

namespace hierarch::sandbox {

double SolverProbe::stepTimeQuantile(const SimulationLog& log, double p) const {
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(log.numRows()));
  for (int r = 0; r < log.numRows(); ++r) times.push_back(log.at(r, time_col_));
  if (times.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(times.size())));
  const auto nth = times.begin() + static_cast<std::ptrdiff_t>(std::min(std::max<std::size_t>(rank, 1), times.size()) - 1);
  std::nth_element(times.begin(), nth, times.end());
  return *nth;
}

SolverProbe::SolverProbe(SimulationLog& log)
    : iterations_col_(log.addColumn("qp_iterations")),
      time_col_(log.addColumn("step_time_us")),
      status_col_(log.addColumn("status_ok")) {
  events_.reserve(2 * kMaxListedFailures + 1);
}

void SolverProbe::recordInstant(const ProbeInstant& now, double* row) {
  const Command& cmd = *now.command;
  ++steps_;
  time_sum_ += now.solve_time_us;
  time_max_ = std::max(time_max_, now.solve_time_us);
  max_iterations_ = std::max(max_iterations_, cmd.iterations);
  const bool failed = !isSolved(cmd.status);
  // A failure (rare) may allocate its message.
  if (failed) {
    ++failed_steps_;
    if (cmd.status == SolveStatus::Relaxed)
      ++relaxed_steps_;
    else
      ++fallback_steps_;
    if (failed_steps_ == 1)
      first_failure_ = "t = " + std::to_string(now.t) + " s: " + toString(cmd.status) + ": " + cmd.message;
    if (failures_in_run_++ == 0 && listed_runs_ < kMaxListedFailures)
      events_.push_back({now.t, std::string("solver: ") + toString(cmd.status) + ": " + cmd.message});
  } else if (failures_in_run_ > 0) {
    if (listed_runs_++ < kMaxListedFailures)
      events_.push_back({now.t, "solver: solved again after " + std::to_string(failures_in_run_) + " failed steps"});
    else if (listed_runs_ == kMaxListedFailures + 1)
      events_.push_back({now.t, "solver: further runs of failed steps not listed (metrics.json counts them)"});
    failures_in_run_ = 0;
  }
  row[iterations_col_] = cmd.iterations;
  row[time_col_] = now.solve_time_us;
  row[status_col_] = failed ? 0.0 : 1.0;
}

void SolverProbe::finish(SimulationLog& log, RunMetrics& m) {
  m.mean_step_time_us = steps_ > 0 ? time_sum_ / steps_ : 0.0;
  m.max_step_time_us = time_max_;
  m.p99_step_time_us = stepTimeQuantile(log, 0.99);
  m.max_qp_iterations = max_iterations_;
  m.failed_steps = failed_steps_;
  m.relaxed_steps = relaxed_steps_;
  m.fallback_steps = fallback_steps_;
}

void SolverProbe::addPlots(PlotRequest& plot) const { plot.status_ok = status_col_; }

}  // namespace hierarch::sandbox
