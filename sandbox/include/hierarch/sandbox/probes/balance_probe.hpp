#pragma once
// Balancing on the scenario's `feet:` (docs/sandbox.md): per foot the centre
// of pressure of Bullet's contact points during the step in the sole frame at
// t (cop_x_/cop_y_<foot>, NaN without contact), its margin to the sole's
// border (cop_margin_<foot>), the normal force and moment of the commanded
// sole wrench at t (fz_/mx_<foot>); the CoM (y) at t against its reference
// (com_y, com_ref_y: the `com_task`'s target) and |tau| at t. Metrics:
// com_rms_error, min_cop_margin, max_foot_slip, fell, mean/max_torque_norm,
// max_abs_foot_moment_x.
#include <vector>

#include "hierarch/model/data.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/probes/scene_lookup.hpp"
#include "hierarch/sandbox/scenario.hpp"

namespace hierarch::sandbox {

class BalanceProbe : public Probe {
 public:
  BalanceProbe(const Scenario& scenario, Controller& controller, const SceneLookup& scene, SimulationLog& log);
  void recordStep(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;

 private:
  struct Foot {
    int frame = -1, link = -2, wrench = -1;  ///< wrench: offset of the 6-D contact variable in Command::wrenches
    double half_x = 0.0, half_y = 0.0, center_x = 0.0, center_y = 0.0;
    int cop_x = -1, cop_y = -1, fz = -1, mx = -1, margin = -1;
    Vector3 initial = Vector3::Zero();
  };
  /// The foot's columns and metrics of one period.
  void recordFoot(Foot& foot, const Command& cmd, bool first, double* row);

  const Model& model_;
  Controller& controller_;
  const SimulationWorld& world_;
  Data kin_;
  std::vector<Foot> feet_;
  int com_task_ = -1, com_y_col_ = -1, com_ref_y_col_ = -1, tau_norm_col_ = -1;
  int steps_ = 0;
  double com_sq_ = 0.0, tau_sum_ = 0.0, base_z0_ = 0.0, base_z_min_ = 0.0;
  double max_torque_norm_ = 0.0, min_cop_margin_ = 0.0, max_foot_slip_ = 0.0, max_abs_foot_moment_x_ = 0.0;
};

}  // namespace hierarch::sandbox
