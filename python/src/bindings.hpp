#pragma once
// The parts of the `hierarch._hierarch` extension module, one file each.
#include <pybind11/pybind11.h>

namespace hierarch::python {

namespace py = pybind11;

void bindErrors(py::module_& m);      ///< ConfigError, ModelError, RegistryError
void bindModel(py::module_& m);       ///< Model, Frame, Body, URDF loading, configurations
void bindData(py::module_& m);        ///< Data and its buffers as numpy views
void bindAlgorithms(py::module_& m);  ///< kinematics, Jacobians, CRBA, RNEA, CoM, centroidal, forward dynamics
void bindYaml(py::module_& m);        ///< load_yaml, to_yaml (dict <-> YAML)
void bindRobotState(py::module_& m);  ///< RobotState
void bindCommand(py::module_& m);     ///< Command, TaskReport, CommandOutput
void bindController(py::module_& m);  ///< Controller and its run-time hierarchy
void bindTaskHandle(py::module_& m);  ///< Task (a handle by name into a Controller)
void bindRegistry(py::module_& m);    ///< the plugin registry

}  // namespace hierarch::python
