// hierarch.RobotState: q, v (and measured contact wrenches) as writeable numpy
// views into the C++ state, so that a loop fills them in place
// (state.q[:] = ...) and Controller.update reads them without a copy.
// Assigning a whole array (state.q = x) copies x and may resize.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "array_views.hpp"
#include "bindings.hpp"
#include "hierarch/problem/robot_state.hpp"

namespace hierarch::python {
namespace {

template <VectorX RobotState::*Member>
void vectorProperty(py::class_<RobotState>& cls, const char* name, const char* doc) {
  cls.def_property(
      name, [](py::object self) { return vectorView(self.cast<RobotState&>().*Member, self, true); },
      [](RobotState& state, const Eigen::Ref<const VectorX>& x) { state.*Member = x; }, doc);
}

}  // namespace

void bindRobotState(py::module_& m) {
  py::class_<RobotState> cls(m, "RobotState", "What the controller reads each period: q (nq), v (nv), measured wrenches");
  cls.def(py::init([](const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& v,
                      std::optional<VectorX> measured_wrenches) {
            RobotState s;
            s.q = q;
            s.v = v;
            if (measured_wrenches) s.measured_wrenches = *measured_wrenches;
            return s;
          }),
          py::arg("q"), py::arg("v"), py::arg("measured_wrenches") = py::none());
  vectorProperty<&RobotState::q>(cls, "q", "configuration, nq (docs/conventions.md)");
  vectorProperty<&RobotState::v>(cls, "v", "velocity, nv");
  vectorProperty<&RobotState::measured_wrenches>(cls, "measured_wrenches",
                                                 "measured contact wrenches in the layout's order (or empty)");
  cls.def("copy", [](const RobotState& s) { return RobotState(s); });
  cls.def("__repr__", [](const RobotState& s) {
    return "<hierarch.RobotState nq " + std::to_string(s.q.size()) + ", nv " + std::to_string(s.v.size()) + ">";
  });
}

}  // namespace hierarch::python
