// The standard task plugin: cartesian, posture, com, momentum, wrench.
#include "hierarch/registry/plugin_api.hpp"
#include "task_factories.hpp"

HIERARCH_PLUGIN("tasks", registrar) {
  registrar.addTask("cartesian", hierarch::tasks::makeCartesianTask);
  registrar.addTask("posture", hierarch::tasks::makePostureTask);
  registrar.addTask("com", hierarch::tasks::makeComTask);
  registrar.addTask("momentum", hierarch::tasks::makeMomentumTask);
  registrar.addTask("wrench", hierarch::tasks::makeWrenchTask);
  registrar.addTask("force", hierarch::tasks::makeForceTask);
}
