#include "hierarch/sandbox/probes/obstacle_probe.hpp"

#include <algorithm>
#include <limits>

#include "hierarch/sandbox/controller_queries.hpp"

namespace hierarch::sandbox {

std::unique_ptr<ObstacleProbe> ObstacleProbe::create(const Scenario& scenario, const Controller& controller, const SceneLookup& scene,
                                                     SimulationLog& log) {
  const SimulationWorld& world = scene.world();
  if (scenario.has_obstacle) {
    const int link = scene.link(scenario.obstacle_node, scenario.obstacle_frame);
    const int o = scene.object(scenario.obstacle_node, scenario.obstacle_object);
    if (world.object(o).type != SceneObjectSpec::Type::Plane)
      scenario.obstacle_node.failAt("object", "'" + scenario.obstacle_object + "' is not a plane");
    return std::unique_ptr<ObstacleProbe>(new ObstacleProbe(world, scenario.obstacle_frame, link, world.object(o).normal,
                                                            world.object(o).offset, 0.0, log));
  }
  const ConfigNode c = constraintOfType(controller, "obstacle-plane");
  if (!c.valid()) return nullptr;
  const std::string frame = c.get<std::string>("frame");
  const int link = scene.link(c, frame);
  return std::unique_ptr<ObstacleProbe>(new ObstacleProbe(world, frame, link, c.vector("normal", 3).normalized(),
                                                          c.get<double>("offset", 0.0),
                                                          c.get<double>("min_distance", 0.0), log));
}

ObstacleProbe::ObstacleProbe(const SimulationWorld& world, std::string frame, int link, const Vector3& normal,
                             double offset, double min_distance, SimulationLog& log)
    : world_(world),
      frame_(std::move(frame)),
      link_(link),
      normal_(normal),
      offset_(offset),
      min_distance_(min_distance),
      col_(log.addColumn("obstacle_distance")) {}

void ObstacleProbe::recordInstant(const ProbeInstant&, double* row) {
  row[col_] = normal_.dot(world_.linkPose(link_).translation) - offset_;
}

void ObstacleProbe::finish(SimulationLog& log, RunMetrics& m) {
  m.min_obstacle_distance = std::numeric_limits<double>::infinity();
  for (int r = 0; r < log.numRows(); ++r) m.min_obstacle_distance = std::min(m.min_obstacle_distance, log.at(r, col_));
}

void ObstacleProbe::addPlots(PlotRequest& plot) const {
  plot.distance = col_;
  plot.min_distance = min_distance_;
}

}  // namespace hierarch::sandbox
