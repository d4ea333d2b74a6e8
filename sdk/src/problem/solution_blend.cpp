#include "hierarch/problem/solution_blend.hpp"

#include <limits>

#include "hierarch/problem/cosine_ramp.hpp"

namespace hierarch {

void SolutionBlend::start(std::unique_ptr<HierarchySolver> outgoing, double t1, double t2, int n, int num_tasks) {
  stop();
  outgoing_ = std::move(outgoing);
  out_.x = VectorX::Zero(n);
  out_.task_objectives = VectorX::Constant(num_tasks, std::numeric_limits<double>::quiet_NaN());
  t1_ = t1, t2_ = t2;
  active_ = outgoing_ != nullptr && t2 > t1;
  if (!active_) stop();
}

void SolutionBlend::stop() {
  active_ = false;
  if (outgoing_) spare_ = std::move(outgoing_);
}

void SolutionBlend::mix(const ControlContext& ctx, const std::vector<Task*>& tasks,
                        const std::vector<Constraint*>& constraints, SolverOutput& incoming) {
  if (!active_) return;
  if (ctx.time >= t2_) {
    stop();
    return;
  }
  out_.status = SolveStatus::NotConfigured;
  out_.iterations = 0;
  out_.message = "";
  out_.failed_level = -1;
  out_.task_objectives.setConstant(std::numeric_limits<double>::quiet_NaN());  // NaN on entry, as the Controller's
  outgoing_->solve(ctx, tasks, constraints, out_);
  incoming.iterations += out_.iterations;
  if (out_.status != SolveStatus::Optimal || !out_.x.allFinite()) {
    stop();  // the incoming hierarchy's solution alone, from now on
    return;
  }
  const double s = cosineProgress(ctx.time, t1_, t2_);
  incoming.x *= s;
  incoming.x.noalias() += (1.0 - s) * out_.x;
  // The solver's own objective residuals belong to one hierarchy: report the
  // tasks' residuals at the blended x instead.
  incoming.task_objectives.setConstant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace hierarch
