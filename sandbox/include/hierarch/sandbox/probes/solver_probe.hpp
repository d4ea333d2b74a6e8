#pragma once
// The controller's solve at t: QP iterations, wall time of
// Controller::update (step_time_us) and whether the problem was solved as
// posed (status_ok: 1 for optimal or limit-violated). It counts the periods
// not solved as posed (RunResult::failed_steps): those relaxed (status
// `relaxed`, RunMetrics::relaxed_steps) and those that got the fallback
// command (RunMetrics::fallback_steps), and lists each run of consecutive
// failures in events.csv (its start with the status and the cause, its end).
// Metrics: mean_step_time_us, p99_step_time_us, max_step_time_us,
// max_qp_iterations and the counts; the task-error plot marks the failed steps.
#include <string>
#include <vector>

#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/scenario_director.hpp"
#include "hierarch/sandbox/simulation_log.hpp"

namespace hierarch::sandbox {

class SolverProbe : public Probe {
 public:
  explicit SolverProbe(SimulationLog& log);
  void recordInstant(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;

  int failedSteps() const { return failed_steps_; }
  /// "t = ...: status: message" of the first period not solved.
  const std::string& firstFailure() const { return first_failure_; }
  /// The starts and ends of the runs of failed steps, in time order.
  const std::vector<EventRecord>* events() const override { return &events_; }

 private:
  /// The p-quantile (nearest rank) of the step_time_us column.
  double stepTimeQuantile(const SimulationLog& log, double p) const;
  static constexpr int kMaxListedFailures = 100;  ///< runs of failures listed in events.csv
  int iterations_col_, time_col_, status_col_;
  double time_sum_ = 0.0, time_max_ = 0.0;
  int max_iterations_ = 0;
  int steps_ = 0, failed_steps_ = 0, relaxed_steps_ = 0, fallback_steps_ = 0;
  int failures_in_run_ = 0, listed_runs_ = 0;
  std::string first_failure_;
  std::vector<EventRecord> events_;
};

}  // namespace hierarch::sandbox
