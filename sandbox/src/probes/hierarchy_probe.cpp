#include "hierarch/sandbox/probes/hierarchy_probe.hpp"

#include <cmath>
#include <limits>

#include "hierarch/sandbox/controller_queries.hpp"

namespace hierarch::sandbox {

HierarchyProbe::HierarchyProbe(Controller& controller,
                               const ScenarioDirector& director, int time_col,
                               std::function<bool(const std::string&)> is_force_task, SimulationLog& log)
    : controller_(controller),
      director_(director),
      time_col_(time_col),
      phase_col_(log.addColumn("phase")),
      is_force_task_(std::move(is_force_task)),
      task_names_(controller.taskNames()) {
  for (const std::string& t : task_names_) err_cols_.push_back(log.addColumn("err_" + t));
  err_source_.assign(task_names_.size(), -1);
  if (director.isGhc())
    for (int i = 0; i < controller.numTasks(); ++i)
      for (int j = i; j < controller.numTasks(); ++j)
        alpha_cols_.push_back(
            {i, j, log.addColumn("alpha_" + controller.task(i).name() + "_" + controller.task(j).name())});
}

void HierarchyProbe::mapTaskReports(const Command& command) {
  structure_seen_ = director_.structureVersion();
  for (std::size_t c = 0; c < task_names_.size(); ++c) {
    err_source_[c] = -1;
    for (std::size_t s = 0; s < command.tasks.size(); ++s)
      if (command.tasks[s].name == task_names_[c]) err_source_[c] = static_cast<int>(s);
  }
}

void HierarchyProbe::recordInstant(const ProbeInstant& now, double* row) {
  const Command& cmd = *now.command;
  if (director_.structureVersion() != structure_seen_) mapTaskReports(cmd);
  row[phase_col_] = director_.currentPhase();
  for (std::size_t c = 0; c < err_cols_.size(); ++c)
    if (err_source_[c] >= 0) row[err_cols_[c]] = cmd.tasks[err_source_[c]].error;
  for (const AlphaColumn& a : alpha_cols_) row[a.col] = director_.alphas().value(a.i, a.j, now.t);
}

void HierarchyProbe::finish(SimulationLog& log, RunMetrics& m) {
  log_ = &log;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int rows = log.numRows();
  m.phases.clear();
  for (const PhaseRecord& p : director_.phases()) {
    PhaseMetrics pm;
    pm.phase = p;
    const double from = p.t_end - 0.1 * (p.t_end - p.t_start);
    for (std::size_t c = 0; c < err_cols_.size(); ++c) {
      const int col = err_cols_[c];
      double sum = 0.0;
      int n = 0;
      for (int r = 0; r < rows; ++r) {
        const double t = log.at(r, time_col_);
        const double e = log.at(r, col);
        if (t >= from - 1e-12 && t <= p.t_end + 1e-12 && std::isfinite(e)) sum += e, ++n;
      }
      if (n == 0)  // a phase shorter than ten periods: its last logged value
        for (int r = rows - 1; r >= 0; --r)
          if (log.at(r, time_col_) <= p.t_end + 1e-12 && std::isfinite(log.at(r, col))) {
            sum = log.at(r, col), n = 1;
            break;
          }
      pm.steady_state_error.emplace_back(task_names_[c], n > 0 ? sum / n : nan);
    }
    m.phases.push_back(pm);
  }
}

void HierarchyProbe::addPlots(PlotRequest& plot) const {
  plot.task_errors = err_cols_;
  plot.ghc = director_.isGhc();
  std::vector<int> varying_existence;
  for (const AlphaColumn& a : alpha_cols_) {
    if (a.i != a.j) plot.alphas.push_back(a.col);
    bool varies = false;
    for (int r = 1; log_ != nullptr && r < log_->numRows() && !varies; ++r) varies = log_->at(r, a.col) != log_->at(0, a.col);
    if (varies && (is_force_task_(controller_.task(a.i).name()) || is_force_task_(controller_.task(a.j).name())))
      plot.force_alphas.push_back(a.col);
    if (varies && a.i == a.j) varying_existence.push_back(a.col);
  }
  if (plot.force_alphas.empty() && !varying_existence.empty()) {
    plot.force_alphas = varying_existence;
    plot.force_alphas_title = "alpha_ii that change (tasks inserted and deleted)";
  }
}

}  // namespace hierarch::sandbox
