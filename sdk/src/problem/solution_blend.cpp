#include "hierarch/problem/solution_blend.hpp"

#include <algorithm>
#include <limits>

#include "hierarch/problem/cosine_ramp.hpp"

namespace hierarch {

void SolutionBlend::start(std::unique_ptr<HierarchySolver> outgoing, double t1, double t2, int n,
                          const std::vector<Task*>& tasks) {
  stop();
  outgoing_ = std::move(outgoing);
  out_.x = VectorX::Zero(n);
  out_.task_objectives = VectorX::Constant(static_cast<int>(tasks.size()), std::numeric_limits<double>::quiet_NaN());
  own_b_.resize(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) own_b_[i] = VectorX::Zero(tasks[i]->dimension());
  t1_ = t1, t2_ = t2;
  active_ = outgoing_ != nullptr && t2 > t1;
  if (!active_) stop();
}

void SolutionBlend::stop() {
  active_ = false;
  if (outgoing_) spare_ = std::move(outgoing_);
}

bool SolutionBlend::solveOutgoing(const ControlContext& ctx, const std::vector<Task*>& tasks,
                                  const std::vector<Constraint*>& constraints) {
  if (!active_) return false;
  if (ctx.time >= t2_) {
    stop();
    return false;
  }
  out_.status = SolveStatus::NotConfigured;
  out_.iterations = 0;
  out_.message = "";
  out_.failed_level = -1;
  out_.task_objectives.setConstant(std::numeric_limits<double>::quiet_NaN());  // NaN on entry, as the Controller's
  outgoing_->solve(ctx, tasks, constraints, out_);
  if (out_.status != SolveStatus::Optimal || !out_.x.allFinite()) {
    stop();  // the incoming hierarchy alone, from now on
    return false;
  }
  return true;
}

void SolutionBlend::steerReferences(double time, const std::vector<Task*>& tasks) {
  const double s = cosineProgress(time, t1_, t2_);
  const std::size_t n = std::min(tasks.size(), own_b_.size());
  for (std::size_t i = 0; i < n; ++i) {
    VectorX& b = tasks[i]->b_;
    if (b.size() != own_b_[i].size()) continue;  // never for the tasks of start()
    own_b_[i] = b;
    b *= s;
    b.noalias() += (1.0 - s) * (tasks[i]->matrix() * out_.x);
  }
}

void SolutionBlend::restoreReferences(const std::vector<Task*>& tasks) {
  const std::size_t n = std::min(tasks.size(), own_b_.size());
  for (std::size_t i = 0; i < n; ++i)
    if (tasks[i]->b_.size() == own_b_[i].size()) tasks[i]->b_ = own_b_[i];
}

void SolutionBlend::mix(const ControlContext& ctx, const std::vector<Task*>& tasks,
                        const std::vector<Constraint*>& constraints, SolverOutput& incoming) {
  const bool solving = active_ && ctx.time < t2_;
  const bool solved = solveOutgoing(ctx, tasks, constraints);
  if (solving) incoming.iterations += out_.iterations;
  if (!solved) return;
  const double s = cosineProgress(ctx.time, t1_, t2_);
  incoming.x *= s;
  incoming.x.noalias() += (1.0 - s) * out_.x;
  // The solver's own objective residuals belong to one hierarchy: report the
  // tasks' residuals at the blended x instead.
  incoming.task_objectives.setConstant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace hierarch
