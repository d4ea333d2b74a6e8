// hierarch.Task: a controller's task by name, its target, gains, feed-forward
// and measurement setters (each rejects wrong sizes with a ValueError naming
// the task and the size it takes).
#include <pybind11/eigen.h>

#include "bindings.hpp"
#include "python_yaml.hpp"
#include "task_handle.hpp"

namespace hierarch::python {

TaskHandle::TaskHandle(Controller& controller, std::string name) : controller_(&controller), name_(std::move(name)) {
  task();
}

MotionTask& TaskHandle::motionTask() const {
  auto* motion = dynamic_cast<MotionTask*>(&task());
  if (motion == nullptr) throw py::type_error("task '" + name_ + "' (" + task().type() + ") is not a motion task");
  return *motion;
}

namespace {

using Vec = Eigen::Ref<const VectorX>;

void requireFullDimension(const TaskHandle& h, const char* what, const Vec& x) {
  const int n = h.task().fullDimension();
  if (x.size() != n)
    throw py::value_error("task '" + h.name() + "': " + what + ": expected " + std::to_string(n) +
                          " numbers (the task's full dimension), got " + std::to_string(x.size()));
}

void bindTargets(py::class_<TaskHandle>& cls) {
  cls.def_property_readonly("target_size", [](const TaskHandle& h) { return h.task().targetSize(); });
  cls.def_property(
      "target", [](const TaskHandle& h) { return h.task().target(); },
      [](const TaskHandle& h, const Vec& target) {
        if (!h.task().setTarget(target))
          throw py::value_error("task '" + h.name() + "' (" + h.task().type() + "): target: expected " +
                                std::to_string(h.task().targetSize()) + " finite numbers, got " +
                                std::to_string(target.size()));
      },
      "the reference in the task type's encoding (docs/config.md, `target` encoding)");
  cls.def_property_readonly("measurement_size", [](const TaskHandle& h) { return h.task().measurementSize(); });
  cls.def(
      "set_measurement",
      [](const TaskHandle& h, const Vec& measurement) {
        if (!h.task().setMeasurement(measurement))
          throw py::value_error("task '" + h.name() + "': measurement: expected " +
                                std::to_string(h.task().measurementSize()) + " finite numbers, got " +
                                std::to_string(measurement.size()));
      },
      py::arg("measurement"));
  cls.def(
      "set_reference_velocity",
      [](const TaskHandle& h, const Vec& x) {
        requireFullDimension(h, "reference velocity", x);
        h.motionTask().setReferenceVelocity(x);
      },
      py::arg("velocity"));
  cls.def(
      "set_reference_acceleration",
      [](const TaskHandle& h, const Vec& x) {
        requireFullDimension(h, "reference acceleration", x);
        h.motionTask().setReferenceAcceleration(x);
      },
      py::arg("acceleration"));
}

void bindGains(py::class_<TaskHandle>& cls) {
  cls.def_property_readonly("kp", [](const TaskHandle& h) { return h.motionTask().kp(); });
  cls.def_property_readonly("kd", [](const TaskHandle& h) { return h.motionTask().kd(); });
  cls.def(
      "set_gains", [](const TaskHandle& h, const Vec& kp, const Vec& kd) { h.motionTask().setGains(kp, kd); },
      py::arg("kp"), py::arg("kd"));
  cls.def_property(
      "weight", [](const TaskHandle& h) { return h.task().weight(); },
      [](const TaskHandle& h, double w) { h.controller().setTaskWeight(h.name(), w); });
}

}  // namespace

void bindTaskHandle(py::module_& m) {
  py::class_<TaskHandle> cls(m, "Task", "A task of a Controller, by name (Controller.task(name))");
  cls.def_property_readonly("name", &TaskHandle::name);
  cls.def_property_readonly("type", [](const TaskHandle& h) { return std::string(h.task().type()); });
  cls.def_property_readonly("dimension", [](const TaskHandle& h) { return h.task().dimension(); },
                            "rows after selection");
  cls.def_property_readonly("full_dimension", [](const TaskHandle& h) { return h.task().fullDimension(); });
  cls.def_property_readonly("is_wrench_task", [](const TaskHandle& h) { return h.task().isWrenchTask(); });
  cls.def_property_readonly("error", [](const TaskHandle& h) { return h.task().error(); },
                            "reference minus current, selected rows, of the last update");
  cls.def_property_readonly("jacobian", [](const TaskHandle& h) { return h.motionTask().jacobian(); },
                            "full-dimension Jacobian of the last update");
  cls.def_property_readonly("config", [](const TaskHandle& h) {
    const Controller& c = h.controller();
    return fromYaml(c.taskConfig(c.taskIndex(h.name())).yaml());
  }, "the task's configuration as a dict");
  bindTargets(cls);
  bindGains(cls);
}

}  // namespace hierarch::python
