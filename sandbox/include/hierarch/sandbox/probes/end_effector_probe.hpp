#pragma once
// The path of one robot frame at t (ee_x, ee_y, ee_z) for the path plot: the
// scenario's `ee_frame`, else the obstacle's frame, else the frame of the
// controller's first cartesian task. No metrics.
#include <memory>
#include <string>

#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/probes/scene_lookup.hpp"
#include "hierarch/sandbox/scenario.hpp"

namespace hierarch::sandbox {

class EndEffectorProbe : public Probe {
 public:
  /// nullptr when no frame is to be tracked (or the default one is not a robot link).
  static std::unique_ptr<EndEffectorProbe> create(const Scenario& scenario, const Controller& controller, const std::string& obstacle_frame,
                                                  const SimulationWorld& world, SimulationLog& log);
  void recordInstant(const ProbeInstant& now, double* row) override;
  void addPlots(PlotRequest& plot) const override;

 private:
  EndEffectorProbe(const SimulationWorld& world, std::string frame, int link, SimulationLog& log);
  const SimulationWorld& world_;
  std::string frame_;
  int link_, x_col_, y_col_, z_col_;
};

}  // namespace hierarch::sandbox
