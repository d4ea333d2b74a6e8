// hierarch.registry(): the process-wide plugin registry, the same one the C++
// side uses (built-ins, then every hierarch-plugin-*.so on the search path:
// $HIERARCH_PLUGIN_PATH, <directory of libhierarch.so>/hierarch/plugins,
// <install prefix>/lib/hierarch/plugins).
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "hierarch/registry/plugin_registry.hpp"

namespace hierarch::python {

void bindRegistry(py::module_& m) {
  py::class_<PluginRegistry, std::unique_ptr<PluginRegistry, py::nodelete>>(m, "Registry",
                                                                             "Type names -> factories, from plugins")
      .def_static("search_path", &PluginRegistry::searchPath)
      .def("load_library", &PluginRegistry::loadLibrary, py::arg("path"),
           "Loads one plugin library; raises RegistryError naming it on failure")
      .def_property_readonly("load_errors", &PluginRegistry::loadErrors,
                             "libraries that failed to load, types registered twice")
      .def("task_types", &PluginRegistry::taskTypes)
      .def("constraint_types", &PluginRegistry::constraintTypes)
      .def("solver_types", &PluginRegistry::solverTypes)
      .def("qp_backend_types", &PluginRegistry::qpBackendTypes)
      .def("provider_of", &PluginRegistry::providerOf, py::arg("kind"), py::arg("type"),
           "the library that registered a type ('built-in' for the SDK's own); kind: task, constraint, solver, qp");
  m.def("registry", &PluginRegistry::global, py::return_value_policy::reference,
        "The process-wide registry (loads the search path on first use)");
}

}  // namespace hierarch::python
