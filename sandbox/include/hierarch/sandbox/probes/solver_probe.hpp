#pragma once
// The controller's solve at t: QP iterations, wall time of
// Controller::update (step_time_us) and whether the status was optimal
// (status_ok). Metrics: mean_step_time_us, max_step_time_us; it also counts
// the periods that were not solved (RunResult::failed_steps).
#include <string>

#include "hierarch/sandbox/probes/probe.hpp"

namespace hierarch::sandbox {

class SolverProbe : public Probe {
 public:
  explicit SolverProbe(SimulationLog& log);
  void recordInstant(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;

  int failedSteps() const { return failed_steps_; }
  /// "t = ...: status: message" of the first period not solved.
  const std::string& firstFailure() const { return first_failure_; }

 private:
  int iterations_col_, time_col_, status_col_;
  double time_sum_ = 0.0, time_max_ = 0.0;
  int steps_ = 0, failed_steps_ = 0;
  std::string first_failure_;
};

}  // namespace hierarch::sandbox
