#pragma once
// The scenario's `arm_force_regulation:`: per entry, Bullet's normal force
// between the frame's link and the object during the step (arm_force_<frame>)
// against its set value. Metrics: arm_force_rms_error (pooled) and
// arm_force_rms_error_per_contact, from `settle` s after each first contact.
#include <vector>

#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/probes/scene_lookup.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/settled_rms.hpp"

namespace hierarch::sandbox {

class ArmForceProbe : public Probe {
 public:
  ArmForceProbe(const std::vector<ArmForceSpec>& arms, const SceneLookup& scene, SimulationLog& log);
  void recordStep(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;

 private:
  struct Arm {
    const ArmForceSpec* spec;
    int link, object, col;
    SettledRms error;
  };
  const SimulationWorld& world_;
  std::vector<Arm> arms_;
};

}  // namespace hierarch::sandbox
