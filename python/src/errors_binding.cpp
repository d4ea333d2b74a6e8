// The SDK's set-up errors as Python exceptions carrying the C++ message
// (file:line: item: what): ConfigError and ModelError derive from ValueError,
// RegistryError from RuntimeError.
#include "bindings.hpp"
#include "hierarch/config/config_error.hpp"
#include "hierarch/model/model_error.hpp"
#include "hierarch/registry/plugin_registry.hpp"

namespace hierarch::python {

void bindErrors(py::module_& m) {
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<ModelError>(m, "ModelError", PyExc_ValueError);
  py::register_exception<RegistryError>(m, "RegistryError", PyExc_RuntimeError);
}

}  // namespace hierarch::python
