#include "hierarch/sandbox/probes/joint_probe.hpp"

#include <algorithm>
#include <cmath>

#include "hierarch/sandbox/controller_queries.hpp"

namespace hierarch::sandbox {

JointProbe::JointProbe(const Controller& controller, double dt, SimulationLog& log)
    : model_(controller.model()), dt_(dt) {
  const Model& model = controller.model();
  for (int i = 0; i < model.nq; ++i) {
    std::string name = "q" + std::to_string(i);
    for (const Body& b : model.bodies)
      if (b.nq == 1 && b.idx_q == i) {
        name = "q_" + b.joint_name;
        joint_columns_.emplace_back(b.joint_name, name);
      }
    if (model.base == BaseType::Floating && i < 7) base_columns_.push_back(name);
    q_cols_.push_back(log.addColumn(name));
  }
  for (int i = 0; i < model.nv; ++i) v_cols_.push_back(log.addColumn("v_" + model.velocity_names[i]));
  for (int k = 0; k < model.numActuated(); ++k)
    tau_cols_.push_back(log.addColumn("tau_" + model.velocity_names[model.actuatedOffset() + k]));
  for (int i = 0; i < model.nv; ++i) qdd_cols_.push_back(log.addColumn("qdd_" + model.velocity_names[i]));
  jerk_col_ = log.addColumn("jerk_abs");
  jerk_integral_col_ = log.addColumn("jerk_integral");
  for (int k = 0; k < model.numActuated(); ++k) actuated_v_cols_.push_back(v_cols_[model.actuatedOffset() + k]);
  torque_limit_ = jointBounds(model, model.effort_limit, constraintOfType(controller, "torque-limits"));
  velocity_limit_ = jointBounds(model, model.velocity_limit, constraintOfType(controller, "joint-velocity-limits"));
  std::vector<double> lower, upper;
  for (const Body& b : model.bodies) {
    if (b.nq != 1 || b.nv != 1) continue;
    limited_q_cols_.push_back(q_cols_[static_cast<std::size_t>(b.idx_q)]);
    lower.push_back(model.lower_position[b.idx_q]);
    upper.push_back(model.upper_position[b.idx_q]);
  }
  position_lower_ = Eigen::Map<const VectorX>(lower.data(), static_cast<int>(lower.size()));
  position_upper_ = Eigen::Map<const VectorX>(upper.data(), static_cast<int>(upper.size()));
}

void JointProbe::recordInstant(const ProbeInstant& now, double* row) {
  for (int i = 0; i < model_.nq; ++i) row[q_cols_[i]] = now.state->q[i];
  for (int i = 0; i < model_.nv; ++i) row[v_cols_[i]] = now.state->v[i];
  for (int i = 0; i < model_.numActuated(); ++i) row[tau_cols_[i]] = now.command->tau[i];
  for (int i = 0; i < model_.nv; ++i) row[qdd_cols_[i]] = now.command->qdd[i];
}

void JointProbe::finish(SimulationLog& log, RunMetrics& m) {
  const int rows = log.numRows();
  m.max_abs_joint_velocity = 0.0;
  m.max_torque_violation = 0.0;
  m.max_position_violation = 0.0;
  for (int r = 0; r < rows; ++r) {
    for (std::size_t k = 0; k < limited_q_cols_.size(); ++k) {
      const double q = log.at(r, limited_q_cols_[k]);
      const int j = static_cast<int>(k);
      m.max_position_violation =
          std::max({m.max_position_violation, position_lower_[j] - q, q - position_upper_[j]});  // inf limits: -inf
    }
    for (const int col : actuated_v_cols_)
      m.max_abs_joint_velocity = std::max(m.max_abs_joint_velocity, std::abs(log.at(r, col)));
    for (std::size_t k = 0; k < tau_cols_.size(); ++k) {
      const double excess = std::abs(log.at(r, tau_cols_[k])) - torque_limit_[static_cast<int>(k)];
      if (excess > m.max_torque_violation) m.max_torque_violation = excess;
    }
  }
  // Jerk by second differences of the measured joint velocities:
  // dddq_k = (v_k - 2 v_{k-1} + v_{k-2}) / dt^2, integrated as sum |dddq| dt.
  double total = 0.0;
  for (int r = 0; r < rows; ++r) {
    double j = 0.0;
    if (r >= 2)
      for (const int col : actuated_v_cols_)
        j += std::abs(log.at(r, col) - 2 * log.at(r - 1, col) + log.at(r - 2, col)) / (dt_ * dt_);
    total += j * dt_;
    log.at(r, jerk_col_) = j;
    log.at(r, jerk_integral_col_) = total;
  }
  m.integrated_jerk_total = total;
}

void JointProbe::addPlots(PlotRequest& plot) const {
  plot.velocities = actuated_v_cols_;
  plot.torques = tau_cols_;
  plot.velocity_limit = velocity_limit_;
  plot.torque_limit = torque_limit_;
  plot.jerk_integral = jerk_integral_col_;
  plot.positions = limited_q_cols_;
  plot.position_lower = position_lower_;
  plot.position_upper = position_upper_;
}

void JointProbe::describeReplay(ReplayChannels& channels) const {
  channels.base_columns = base_columns_;
  channels.joint_columns = joint_columns_;
}

}  // namespace hierarch::sandbox
