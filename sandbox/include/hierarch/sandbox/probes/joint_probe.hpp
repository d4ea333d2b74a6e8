#pragma once
// The robot's joints: q_*, v_* (measured at t), tau_*, qdd_* (commanded at t;
// the realised accelerations are the differences of the v_ columns), and the
// jerk of the measured velocities (jerk_abs, jerk_integral). Metrics:
// max_abs_joint_velocity, max_torque_violation (against the torque-limits
// constraint's bounds, else the URDF's), integrated_jerk_total.
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/model/model.hpp"
#include "hierarch/sandbox/probes/probe.hpp"

namespace hierarch::sandbox {

class JointProbe : public Probe {
 public:
  JointProbe(const Controller& controller, double dt, SimulationLog& log);
  void recordInstant(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;
  void describeReplay(ReplayChannels& channels) const override;

 private:
  const Model& model_;
  double dt_;
  std::vector<std::string> base_columns_;  ///< floating base: q0 ... q6
  std::vector<std::pair<std::string, std::string>> joint_columns_;  ///< joint, its q column
  std::vector<int> q_cols_, v_cols_, tau_cols_, qdd_cols_;
  std::vector<int> actuated_v_cols_;  ///< v_ columns of the actuated joints
  int jerk_col_ = -1, jerk_integral_col_ = -1;
  VectorX torque_limit_, velocity_limit_;
  std::vector<int> limited_q_cols_;        ///< q_ columns of the one-DoF joints
  VectorX position_lower_, position_upper_;  ///< their URDF limits
};

}  // namespace hierarch::sandbox
