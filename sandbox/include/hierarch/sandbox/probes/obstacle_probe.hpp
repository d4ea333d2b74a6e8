#pragma once
// The distance of a robot frame to an obstacle plane at t
// (obstacle_distance): the scenario's `obstacle: {frame, object}` (a plane of
// the scene), else the controller's obstacle-plane constraint (its frame,
// normal, offset; its min_distance drawn in the plot). Metric:
// min_obstacle_distance.
#include <memory>
#include <string>

#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/probes/scene_lookup.hpp"
#include "hierarch/sandbox/scenario.hpp"

namespace hierarch::sandbox {

class ObstacleProbe : public Probe {
 public:
  /// nullptr when the scenario has no obstacle.
  static std::unique_ptr<ObstacleProbe> create(const Scenario& scenario, const Controller& controller,
                                               const SceneLookup& scene, SimulationLog& log);
  const std::string& frame() const { return frame_; }

  void recordInstant(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;

 private:
  ObstacleProbe(const SimulationWorld& world, std::string frame, int link, const Vector3& normal, double offset,
                double min_distance, SimulationLog& log);
  const SimulationWorld& world_;
  std::string frame_;
  int link_;
  Vector3 normal_;
  double offset_, min_distance_;
  int col_;
};

}  // namespace hierarch::sandbox
