// What the Controller does when a step cannot be solved as posed: name the
// hard row that makes it infeasible, relax the hard inequalities by the least
// amount and solve again (the `relax` fallback), or command damped gravity
// compensation within the torque bounds. Allocation-free: messages are
// written into the reserved capacity of Command::message.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"

namespace hierarch {
namespace {

/// Appends printf-style text to `out` within its capacity (no allocation).
template <typename... Args>
void appendFormatted(std::string& out, const char* format, Args... args) {
  char text[256];
  std::snprintf(text, sizeof text, format, args...);
  const std::size_t room = out.capacity() > out.size() ? out.capacity() - out.size() : 0;
  out.append(text, std::min(room, std::char_traits<char>::length(text)));
}

}  // namespace

void Controller::describeFailureCause(bool relaxed) {
  const FailureCause& cause = command_.cause;
  command_.message.clear();
  if (cause.constraint < 0) {
    appendFormatted(command_.message, "infeasible: the hard equalities contradict each other (%s)",
                    relaxation_.message().c_str());
    return;
  }
  const Constraint& k = *constraint_views_[static_cast<std::size_t>(cause.constraint)];
  char where[96];
  k.describeInequality(cause.row, where, sizeof where);
  appendFormatted(command_.message, "infeasible: constraint '%s' (type '%s') %s: its %s bound is out of reach by %.3g",
                  k.name().c_str(), k.type(), where, cause.lower ? "lower" : "upper", cause.by);
  if (cause.level >= 0) appendFormatted(command_.message, ", at level %d", cause.level);
  if (relaxed) appendFormatted(command_.message, "; solved with the hard inequalities widened by the least amount");
}

void Controller::recoverInfeasibleStep(const ControlContext& ctx) {
  command_.cause = FailureCause{};
  command_.cause.level = output_.failed_level;
  if (!relaxation_.solve(constraint_views_)) {
    describeFailureCause(false);
    return;
  }
  const ElasticRelaxation::Culprit& culprit = relaxation_.culprit();
  command_.cause.constraint = culprit.constraint;
  command_.cause.row = culprit.row;
  command_.cause.lower = culprit.lower;
  command_.cause.by = culprit.by;
  if (fallback_.mode != FallbackPolicy::Mode::Relax || culprit.constraint < 0) {
    describeFailureCause(false);
    return;
  }
  for (std::size_t c = 0; c < constraint_views_.size(); ++c) {
    Constraint& k = *constraint_views_[c];
    for (int r = 0; r < k.numInequalities(); ++r) {
      const double w = relaxation_.widening(static_cast<int>(c), r);
      // A little beyond the least widening: the solvers' own tolerances.
      if (w > 0.0) k.relaxInequality(r, w + 1e-7 * (1.0 + w));
    }
  }
  output_.status = SolveStatus::NotConfigured;
  output_.message = "";
  output_.failed_level = -1;
  output_.task_objectives.setConstant(std::numeric_limits<double>::quiet_NaN());
  solver_->solve(ctx, task_views_, constraint_views_, output_);
  command_.iterations += output_.iterations + relaxation_.iterations();
  const bool relaxed = output_.status == SolveStatus::Optimal && output_.x.allFinite();
  describeFailureCause(relaxed);
  if (relaxed)
    command_.status = SolveStatus::Relaxed;
  else
    appendFormatted(command_.message, "; the relaxed problem failed too (%s): damped gravity compensation",
                    toString(output_.status));
}

void Controller::writeFallback(const RobotState& state, bool state_valid) {
  command_.qdd.setZero();
  command_.wrenches.setZero();
  command_.tau.setZero();
  if (!state_valid) return;
  const VectorX& g = generalizedGravity(model_, data_, state.q);
  const int off = layout_.actuatedOffset();
  command_.tau = g.segment(off, layout_.numActuated()) - fallback_.damping * state.v.segment(off, layout_.numActuated());
  clampToTorqueBounds();
  if (!command_.tau.allFinite()) command_.tau.setZero();
}

void Controller::clampToTorqueBounds() {
  // A torque bound is an inequality row whose only non-zero entry is on one tau.
  const int t0 = layout_.tauOffset(), na = layout_.numActuated();
  for (const Constraint* k : constraint_views_) {
    if (!k->enabled()) continue;
    const MatrixX& A = k->inequalityMatrix();
    for (int r = 0; r < k->numInequalities(); ++r) {
      int column = -1, nonzeros = 0;
      for (int j = 0; j < A.cols() && nonzeros < 2; ++j)
        if (A(r, j) != 0.0) column = j, ++nonzeros;
      if (nonzeros != 1 || column < t0 || column >= t0 + na || !(A(r, column) > 0.0)) continue;
      const double a = A(r, column);
      double& tau = command_.tau[column - t0];
      tau = std::clamp(tau, std::min(k->lowerBound()[r] / a, k->upperBound()[r] / a), k->upperBound()[r] / a);
    }
  }
}

}  // namespace hierarch
