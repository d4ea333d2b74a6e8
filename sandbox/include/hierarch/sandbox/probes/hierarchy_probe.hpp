#pragma once
// The hierarchy as the director drives it: the phase index, each task's
// error (err_<task>, from the command at t; NaN while the task is absent)
// and, under GHC, the priority matrix (alpha_<task i>_<task j>). Metrics: per
// phase of the director, each task's mean error over the phase's last 10%.
#include <functional>
#include <string>
#include <vector>

#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/scenario_director.hpp"

namespace hierarch::sandbox {

class HierarchyProbe : public Probe {
 public:
  /// `is_force_task` tells which tasks get a measured force (their alphas are plotted apart).
  HierarchyProbe(Controller& controller, const ScenarioDirector& director,
                 int time_col, std::function<bool(const std::string&)> is_force_task, SimulationLog& log);
  void recordInstant(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;

 private:
  struct AlphaColumn {
    int i, j, col;
  };
  /// err_source_ from the command's task reports, after tasks were added or removed.
  void mapTaskReports(const Command& command);

  Controller& controller_;
  const ScenarioDirector& director_;
  int time_col_, phase_col_;
  std::function<bool(const std::string&)> is_force_task_;
  std::vector<std::string> task_names_;
  std::vector<int> err_cols_;
  std::vector<int> err_source_;  ///< per error column: index in Command::tasks, -1 absent
  int structure_seen_ = -1;
  std::vector<AlphaColumn> alpha_cols_;
  const SimulationLog* log_ = nullptr;  ///< for the plots (which alphas vary)
};

}  // namespace hierarch::sandbox
