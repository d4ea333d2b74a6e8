// A plugin whose registration function registers one task type and then
// throws. The registry must report it as a load error, keep going, and leave
// no type of it registered ("half-registered-task" must not appear).
#include <memory>
#include <stdexcept>

#include "hierarch/problem/task.hpp"
#include "hierarch/registry/plugin_api.hpp"

HIERARCH_PLUGIN("test-throwing", registrar) {
  registrar.addTask("half-registered-task", [](const hierarch::TaskSetup&) { return std::unique_ptr<hierarch::Task>(); });
  throw std::runtime_error("cannot find my calibration table");
}
