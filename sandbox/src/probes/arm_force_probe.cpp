#include "hierarch/sandbox/probes/arm_force_probe.hpp"

namespace hierarch::sandbox {

ArmForceProbe::ArmForceProbe(const std::vector<ArmForceSpec>& arms, const SceneLookup& scene, SimulationLog& log)
    : world_(scene.world()) {
  for (const ArmForceSpec& a : arms)
    arms_.push_back({&a, scene.contactLink(a.node, a.frame), scene.object(a.node, a.object),
                     log.addColumn("arm_force_" + a.frame), SettledRms(a.settle)});
}

void ArmForceProbe::recordStep(const ProbeInstant& now, double* row) {
  for (Arm& a : arms_) {
    const double fn = world_.normalContactForce(a.link, a.object);
    row[a.col] = fn;
    a.error.observe(now.t, fn > 0.0);  // from settle s after the first contact, in contact or not
    const double e = fn - a.spec->value;
    if (a.error.settled(now.t)) a.error.add(e * e);
  }
}

void ArmForceProbe::finish(SimulationLog&, RunMetrics& m) {
  m.has_arm_forces = true;
  SettledRms pooled;
  for (const Arm& a : arms_) {
    m.arm_force_per_contact.emplace_back(a.spec->frame, a.error.rms());
    pooled.pool(a.error);
  }
  m.arm_force_rms_error = pooled.rms();
}

void ArmForceProbe::addPlots(PlotRequest& plot) const {
  for (const Arm& a : arms_) {
    plot.arm_forces.push_back(a.col);
    plot.arm_force_values.push_back(a.spec->value);
  }
}

}  // namespace hierarch::sandbox
