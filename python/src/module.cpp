// `hierarch._hierarch`: the SDK for Python (docs/python.md). The package
// `hierarch` (python/hierarch/__init__.py) re-exports everything here.
#include "bindings.hpp"

PYBIND11_MODULE(_hierarch, m) {
  m.doc() = "Hierarch: hierarchical whole-body control (rigid-body dynamics, controller, plugin registry)";
  using namespace hierarch::python;
  bindErrors(m);
  bindModel(m);
  bindData(m);
  bindAlgorithms(m);
  bindYaml(m);
  bindRobotState(m);
  bindCommand(m);
  bindTaskHandle(m);
  bindController(m);
  bindRegistry(m);
}
