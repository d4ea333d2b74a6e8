#pragma once
// The scenario's `force_reference: {frame, object, value, settle}`: Bullet's
// normal contact force between the frame's link and the object during the
// step (contact_force). Metric: contact_force_rms_error, the rms of force -
// value over the periods in contact from `settle` s after the first contact.
#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/probes/scene_lookup.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/settled_rms.hpp"

namespace hierarch::sandbox {

class ContactForceProbe : public Probe {
 public:
  ContactForceProbe(const Scenario& scenario, const SceneLookup& scene, SimulationLog& log);
  void recordStep(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;

 private:
  const SimulationWorld& world_;
  int link_, object_, col_;
  double reference_;
  SettledRms error_;
};

}  // namespace hierarch::sandbox
