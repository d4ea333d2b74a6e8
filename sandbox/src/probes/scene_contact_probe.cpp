#include "hierarch/sandbox/probes/scene_contact_probe.hpp"

namespace hierarch::sandbox {

SceneContactProbe::SceneContactProbe(const SimulationWorld& world, SimulationLog& log) : world_(world) {
  for (int o = 0; o < world.numObjects(); ++o) force_cols_.push_back(log.addColumn("force_" + world.object(o).name));
  for (int o = 0; o < world.numObjects(); ++o)
    if (world.springTable(o)) table_cols_.emplace_back(o, log.addColumn("table_height_" + world.object(o).name));
  contacts_col_ = log.addColumn("robot_contact_points");
}

void SceneContactProbe::recordInstant(const ProbeInstant&, double* row) {
  for (const auto& [object, col] : table_cols_) row[col] = world_.springTable(object)->height();
}

void SceneContactProbe::recordStep(const ProbeInstant&, double* row) {
  for (int o = 0; o < world_.numObjects(); ++o)
    row[force_cols_[o]] = world_.normalContactForce(SimulationWorld::kAllLinks, o);
  row[contacts_col_] = world_.robotContactPoints();
}

}  // namespace hierarch::sandbox
