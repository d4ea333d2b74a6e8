#pragma once
// The scene as the robot touches it: per scene object the normal contact
// force on the whole robot during the step (force_<object>), each spring
// table's height at t (table_height_<object>), and the number of the robot's
// contact points (robot_contact_points). No metrics.
#include <vector>

#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::sandbox {

class SceneContactProbe : public Probe {
 public:
  SceneContactProbe(const SimulationWorld& world, SimulationLog& log);
  void recordInstant(const ProbeInstant& now, double* row) override;
  void recordStep(const ProbeInstant& now, double* row) override;

 private:
  const SimulationWorld& world_;
  std::vector<int> force_cols_;
  std::vector<std::pair<int, int>> table_cols_;  ///< object, column
  int contacts_col_ = -1;
};

}  // namespace hierarch::sandbox
