#include "hierarch/sandbox/probes/balance_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hierarch/model/center_of_mass.hpp"
#include "hierarch/model/kinematics.hpp"

namespace hierarch::sandbox {

BalanceProbe::BalanceProbe(const Scenario& scenario, Controller& controller, const SceneLookup& scene,
                           SimulationLog& log)
    : model_(controller.model()), controller_(controller), world_(scene.world()), kin_(controller.model()) {
  for (const FootSpec& f : scenario.feet) {
    Foot foot;
    foot.frame = model_.frameIndex(f.frame);
    if (foot.frame < 0) f.node.failAt("frame", "unknown robot frame '" + f.frame + "'");
    foot.link = scene.contactLink(f.node, f.frame);
    for (const ContactVariable& cv : controller.layout().contacts())
      if (cv.frame == foot.frame && cv.dimension == 6) foot.wrench = cv.offset - controller.layout().wrenchOffset();
    foot.half_x = f.size_x / 2, foot.half_y = f.size_y / 2;
    foot.center_x = f.center_x, foot.center_y = f.center_y;
    foot.cop_x = log.addColumn("cop_x_" + f.frame);
    foot.cop_y = log.addColumn("cop_y_" + f.frame);
    foot.fz = log.addColumn("fz_" + f.frame);
    foot.mx = log.addColumn("mx_" + f.frame);
    foot.margin = log.addColumn("cop_margin_" + f.frame);
    feet_.push_back(foot);
  }
  com_task_ = controller.taskIndex(scenario.com_task);
  if (com_task_ < 0 || std::string(controller.task(com_task_).type()) != "com" ||
      controller.task(com_task_).dimension() != controller.task(com_task_).fullDimension())
    scenario.root.failAt("com_task", "no CoM task '" + scenario.com_task + "' (type com, 3-D or horizontal, no selection)");
  com_y_col_ = log.addColumn("com_y");
  com_ref_y_col_ = log.addColumn("com_ref_y");
  tau_norm_col_ = log.addColumn("tau_norm");
}

void BalanceProbe::recordStep(const ProbeInstant& now, double* row) {
  const VectorX& q = now.state->q;
  const Command& cmd = *now.command;
  forwardKinematics(model_, kin_, q);
  const Vector3& com = centerOfMass(model_, kin_, q);
  const VectorX& e = controller_.task(com_task_).error();
  const double tn = cmd.tau.norm();
  row[com_y_col_] = com.y();
  row[com_ref_y_col_] = com.y() + e[1];
  row[tau_norm_col_] = tn;
  com_sq_ += e.squaredNorm();
  tau_sum_ += tn;
  max_torque_norm_ = std::max(max_torque_norm_, tn);
  const bool first = steps_++ == 0;
  if (first) base_z0_ = base_z_min_ = q[2], min_cop_margin_ = std::numeric_limits<double>::infinity();
  base_z_min_ = std::min(base_z_min_, q[2]);
  for (Foot& f : feet_) recordFoot(f, cmd, first, row);
}

void BalanceProbe::recordFoot(Foot& f, const Command& cmd, bool first, double* row) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Transform& X = kin_.oMf[f.frame];
  if (first) f.initial = X.translation;
  max_foot_slip_ = std::max(max_foot_slip_, (X.translation - f.initial).head<2>().norm());
  Vector3 cop = X.translation;
  const double fn = world_.linkCenterOfPressure(f.link, cop);
  const Vector3 local = X.rotation.transpose() * (cop - X.translation);
  const double margin =
      std::min(f.half_x - std::abs(local.x() - f.center_x), f.half_y - std::abs(local.y() - f.center_y));
  row[f.cop_x] = fn > 0.0 ? local.x() : nan;
  row[f.cop_y] = fn > 0.0 ? local.y() : nan;
  row[f.margin] = fn > 0.0 ? margin : nan;
  if (fn > 0.0) min_cop_margin_ = std::min(min_cop_margin_, margin);
  row[f.fz] = f.wrench >= 0 ? cmd.wrenches[f.wrench + 2] : 0.0;
  row[f.mx] = f.wrench >= 0 ? cmd.wrenches[f.wrench + 3] : 0.0;
  if (f.wrench >= 0) max_abs_foot_moment_x_ = std::max(max_abs_foot_moment_x_, std::abs(cmd.wrenches[f.wrench + 3]));
}

void BalanceProbe::finish(SimulationLog&, RunMetrics& m) {
  m.has_feet = true;
  m.com_rms_error = steps_ > 0 ? std::sqrt(com_sq_ / steps_) : 0.0;
  m.mean_torque_norm = steps_ > 0 ? tau_sum_ / steps_ : 0.0;
  m.max_torque_norm = max_torque_norm_;
  m.max_foot_slip = max_foot_slip_;
  m.max_abs_foot_moment_x = max_abs_foot_moment_x_;
  m.fell = base_z0_ - base_z_min_ > 0.2;
  m.min_cop_margin = std::isinf(min_cop_margin_) ? std::numeric_limits<double>::quiet_NaN() : min_cop_margin_;
}

void BalanceProbe::addPlots(PlotRequest& plot) const {
  plot.com_y = com_y_col_, plot.com_ref_y = com_ref_y_col_, plot.tau_norm = tau_norm_col_;
  for (const Foot& f : feet_) plot.cop_y.push_back(f.cop_y), plot.moment_x.push_back(f.mx);
}

}  // namespace hierarch::sandbox
