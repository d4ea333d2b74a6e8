#include "hierarch/sandbox/probes/contact_force_probe.hpp"

namespace hierarch::sandbox {

ContactForceProbe::ContactForceProbe(const Scenario& scenario, const SceneLookup& scene, SimulationLog& log)
    : world_(scene.world()),
      link_(scene.contactLink(scenario.force_reference_node, scenario.force_reference.frame)),
      object_(scene.object(scenario.force_reference_node, scenario.force_reference.object)),
      col_(log.addColumn("contact_force")),
      reference_(scenario.force_reference.force_above),
      error_(scenario.force_settle) {}

void ContactForceProbe::recordStep(const ProbeInstant& now, double* row) {
  const double f = world_.normalContactForce(link_, object_);
  row[col_] = f;
  error_.observe(now.t, f > 0.0);
  if (f > 0.0 && error_.settled(now.t)) error_.add((f - reference_) * (f - reference_));
}

void ContactForceProbe::finish(SimulationLog&, RunMetrics& m) { m.contact_force_rms_error = error_.rms(); }

void ContactForceProbe::addPlots(PlotRequest& plot) const {
  plot.contact_force = col_;
  plot.force_reference = reference_;
}

}  // namespace hierarch::sandbox
