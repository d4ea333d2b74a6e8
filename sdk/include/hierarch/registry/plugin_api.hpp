#pragma once
// What a plugin library implements: one C entry point, `hierarch_plugin_info`,
// that states the ABI it was built against and registers its factories by
// type name. Write it with the HIERARCH_PLUGIN macro:
//
//   #include <hierarch/registry/plugin_api.hpp>
//   HIERARCH_PLUGIN("my-tasks", registrar) {
//     registrar.addTask("my-task", [](const hierarch::TaskSetup& setup) {
//       return std::make_unique<MyTask>(setup);
//     });
//   }
#include <functional>
#include <memory>
#include <string>

#include "hierarch/config/config_node.hpp"

/// Bumped whenever a type a plugin sees changes layout or meaning.
#define HIERARCH_PLUGIN_ABI_VERSION 5

namespace hierarch {

class Task;
class Constraint;
class HierarchySolver;
class QpBackend;
struct TaskSetup;
struct ConstraintSetup;
struct SolverSetup;

using TaskFactory = std::function<std::unique_ptr<Task>(const TaskSetup&)>;
using ConstraintFactory = std::function<std::unique_ptr<Constraint>(const ConstraintSetup&)>;
using SolverFactory = std::function<std::unique_ptr<HierarchySolver>(const SolverSetup&)>;
using QpBackendFactory = std::function<std::unique_ptr<QpBackend>(const ConfigNode& options)>;

/// Handed to a plugin's registration function.
class PluginRegistrar {
 public:
  virtual ~PluginRegistrar() = default;
  virtual void addTask(const std::string& type, TaskFactory factory) = 0;
  virtual void addConstraint(const std::string& type, ConstraintFactory factory) = 0;
  virtual void addSolver(const std::string& type, SolverFactory factory) = 0;
  virtual void addQpBackend(const std::string& type, QpBackendFactory factory) = 0;
};

}  // namespace hierarch

extern "C" {
struct HierarchPluginInfo {
  int abi_version;
  const char* name;
  void (*register_factories)(hierarch::PluginRegistrar& registrar);
};
}

#define HIERARCH_PLUGIN(plugin_name, registrar_name)                                        \
  static void hierarchRegisterFactories(hierarch::PluginRegistrar& registrar_name);        \
  extern "C" __attribute__((visibility("default"))) const HierarchPluginInfo*              \
  hierarch_plugin_info() {                                                                 \
    static const HierarchPluginInfo info{HIERARCH_PLUGIN_ABI_VERSION, plugin_name,         \
                                         &hierarchRegisterFactories};                      \
    return &info;                                                                          \
  }                                                                                        \
  static void hierarchRegisterFactories(hierarch::PluginRegistrar& registrar_name)
