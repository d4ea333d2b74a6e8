#include "hierarch/sandbox/probes/end_effector_probe.hpp"

#include "hierarch/sandbox/controller_queries.hpp"

namespace hierarch::sandbox {

std::unique_ptr<EndEffectorProbe> EndEffectorProbe::create(const Scenario& scenario, const Controller& controller, const std::string& obstacle_frame,
                                                           const SimulationWorld& world, SimulationLog& log) {
  const std::string frame = !scenario.tracked_frame.empty() ? scenario.tracked_frame
                            : !obstacle_frame.empty()       ? obstacle_frame
                                                            : firstCartesianFrame(controller);
  if (frame.empty()) return nullptr;
  const int link = world.robotLink(frame);
  if (link < -1) {
    if (!scenario.tracked_frame.empty()) scenario.root.failAt("ee_frame", "unknown robot frame '" + frame + "'");
    return nullptr;
  }
  return std::unique_ptr<EndEffectorProbe>(new EndEffectorProbe(world, frame, link, log));
}

EndEffectorProbe::EndEffectorProbe(const SimulationWorld& world, std::string frame, int link, SimulationLog& log)
    : world_(world),
      frame_(std::move(frame)),
      link_(link),
      x_col_(log.addColumn("ee_x")),
      y_col_(log.addColumn("ee_y")),
      z_col_(log.addColumn("ee_z")) {}

void EndEffectorProbe::recordInstant(const ProbeInstant&, double* row) {
  const Vector3 p = world_.linkPose(link_).translation;
  row[x_col_] = p.x(), row[y_col_] = p.y(), row[z_col_] = p.z();
}

void EndEffectorProbe::addPlots(PlotRequest& plot) const {
  plot.ee_x = x_col_;
  plot.ee_z = z_col_;
  plot.ee_frame = frame_;
}

}  // namespace hierarch::sandbox
