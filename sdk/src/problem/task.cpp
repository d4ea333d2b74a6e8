#include "hierarch/problem/task.hpp"

#include <cmath>

namespace hierarch {
namespace {

bool finiteNonNegative(const Eigen::Ref<const VectorX>& x) { return x.allFinite() && (x.array() >= 0.0).all(); }

}  // namespace

Task::Task(const TaskSetup& setup, int full_dimension) : name_(setup.name), full_dimension_(full_dimension) {
  weight_ = setup.config.get<double>("weight", 1.0);
  if (!(weight_ >= 0.0) || !std::isfinite(weight_)) setup.config.failAt("weight", "must be a finite non-negative number");
  const VectorX mask = setup.config.vector("selection", full_dimension, VectorX::Ones(full_dimension));
  for (int i = 0; i < full_dimension; ++i) {
    if (mask[i] != 0.0 && mask[i] != 1.0) setup.config.failAt("selection", "entries must be 0 or 1");
    if (mask[i] == 1.0) selected_.push_back(i);
  }
  if (selected_.empty()) setup.config.failAt("selection", "selects no axis");
  A_ = MatrixX::Zero(dimension(), setup.layout.size());
  b_ = VectorX::Zero(dimension());
  error_ = VectorX::Zero(dimension());
}

MotionTask::MotionTask(const TaskSetup& setup, int full_dimension, bool gain_maps) : Task(setup, full_dimension) {
  const int n = full_dimension;
  const ConfigNode& c = setup.config;
  auto gain = [&](const char* key, const VectorX& fallback) -> VectorX {
    if (!c.has(key) || !c.child(key).isMap()) return c.vector(key, n, fallback);
    if (!gain_maps) c.failAt(key, "expected a number or a list of " + std::to_string(n) + " numbers");
    return fallback;
  };
  kp_ = gain("kp", VectorX::Constant(n, 30.0));
  // Critically damped by default: kd = 2 sqrt(kp).
  kd_ = gain("kd", VectorX(2.0 * kp_.cwiseMax(0.0).cwiseSqrt()));
  ki_ = gain("ki", VectorX::Zero(n));
  integral_limit_ = c.vector("integral_limit", n, VectorX::Constant(n, std::numeric_limits<double>::infinity()));
  if (!finiteNonNegative(kp_)) c.failAt("kp", "gains must be finite and non-negative");
  if (!finiteNonNegative(kd_)) c.failAt("kd", "gains must be finite and non-negative");
  if (!finiteNonNegative(ki_)) c.failAt("ki", "gains must be finite and non-negative");
  if ((integral_limit_.array().isNaN()).any() || (integral_limit_.array() < 0).any())
    c.failAt("integral_limit", "must be non-negative (.inf: no limit)");
  const std::string in_transitions = c.get<std::string>("integral_in_transitions", "hold");
  if (in_transitions != "hold" && in_transitions != "keep")
    c.failAt("integral_in_transitions", "must be 'hold' (no integration while the hierarchy around the task "
                                        "changes) or 'keep', not '" + in_transitions + "'");
  hold_in_transitions_ = in_transitions == "hold";
  velocity_ref_ = VectorX::Zero(n);
  acceleration_ref_ = VectorX::Zero(n);
  integral_ = VectorX::Zero(n);
  jacobian_ = MatrixX::Zero(n, setup.model.nv);
  drift_ = VectorX::Zero(n);
  full_error_ = VectorX::Zero(n);
  desired_ = VectorX::Zero(n);
}

void Task::setWeight(double weight) {
  if (!(weight >= 0.0) || !std::isfinite(weight))
    throw ConfigError("task '" + name_ + "': setWeight: the weight must be a finite non-negative number, got " +
                      std::to_string(weight));
  weight_ = weight;
}

void MotionTask::setGains(const Eigen::Ref<const VectorX>& kp, const Eigen::Ref<const VectorX>& kd) {
  auto check = [&](const char* gain, const Eigen::Ref<const VectorX>& k) {
    const std::string where = "task '" + name() + "': setGains: " + gain;
    if (k.size() != fullDimension())
      throw ConfigError(where + " has " + std::to_string(k.size()) + " entries, expected " +
                        std::to_string(fullDimension()));
    if (!finiteNonNegative(k)) throw ConfigError(where + " must be finite and non-negative");
  };
  check("kp", kp);
  check("kd", kd);
  kp_ = kp;
  kd_ = kd;
}

void MotionTask::update(const ControlContext& ctx) {
  evaluate(ctx, jacobian_, drift_, full_error_);
  if (!integral_held_) {
    integral_ += full_error_ * ctx.dt;
    integral_ = integral_.cwiseMax(-integral_limit_).cwiseMin(integral_limit_);
  }
  // xdd* = xdd_ref + Kp e + Kd (xd_ref - J v) + Ki int(e)
  desired_.noalias() = jacobian_ * ctx.state.v;
  desired_ = velocity_ref_ - desired_;
  desired_ = acceleration_ref_ + kp_.cwiseProduct(full_error_) + kd_.cwiseProduct(desired_) + ki_.cwiseProduct(integral_);
  const std::vector<int>& rows = selected();
  const int nv = ctx.layout.nv();
  for (int r = 0; r < dimension(); ++r) {
    const int k = rows[r];
    A_.row(r).head(nv) = jacobian_.row(k);
    b_[r] = desired_[k] - drift_[k];
    error_[r] = full_error_[k];
  }
}

void MotionTask::desiredWrench(const ControlContext& ctx, Eigen::Ref<VectorX> wrench) const {
  const std::vector<int>& rows = selected();
  for (int r = 0; r < dimension(); ++r) {
    const int k = rows[r];
    const double jv = jacobian_.row(k).dot(ctx.state.v);
    wrench[r] = kp_[k] * full_error_[k] + kd_[k] * (velocity_ref_[k] - jv) + ki_[k] * integral_[k];
  }
}

}  // namespace hierarch
