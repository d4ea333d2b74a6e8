// `_allocation_counter`: a test-only module that counts heap allocations from
// Python (tests/support/allocation_counter.cpp, preloaded with LD_PRELOAD so
// that its malloc replaces the C library's for the whole process).
//
//   start() / stop() -> count       around any Python code
//   count_update(controller, state, t)   allocations inside Controller::update alone
//   update_into_baseline(controller, state, t, out)   update_into's signature,
//       doing nothing: what pybind11's call dispatch itself allocates
#include <pybind11/pybind11.h>

#include "command_output.hpp"
#include "support/allocation_counter.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_allocation_counter, m) {
  py::module_::import("hierarch._hierarch");
  m.def("start", &hierarch::test::startCountingAllocations);
  m.def("stop", &hierarch::test::stopCountingAllocations);
  m.def(
      "count_update",
      [](hierarch::Controller& controller, const hierarch::RobotState& state, double t) {
        hierarch::test::startCountingAllocations();
        controller.update(state, t);
        return hierarch::test::stopCountingAllocations();
      },
      py::arg("controller"), py::arg("state"), py::arg("t"));
  m.def(
      "update_into_baseline",
      [](hierarch::Controller&, const hierarch::RobotState&, double, hierarch::python::CommandOutput&) { return true; },
      py::arg("controller"), py::arg("state"), py::arg("t"), py::arg("out"));
}
