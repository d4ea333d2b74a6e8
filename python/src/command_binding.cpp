// hierarch.Command (a copy of a command: its arrays are views into the copy),
// hierarch.TaskReport, and hierarch.CommandOutput (update_into's buffers).
#include <pybind11/stl.h>

#include <algorithm>

#include "array_views.hpp"
#include "bindings.hpp"
#include "command_output.hpp"

namespace hierarch::python {

CommandOutput::CommandOutput(const Controller& controller)
    : tau(VectorX::Zero(controller.layout().numActuated())),
      qdd(VectorX::Zero(controller.layout().nv())),
      wrenches(VectorX::Zero(controller.layout().numWrenches())),
      task_errors(VectorX::Zero(controller.numTasks())),
      task_residuals(VectorX::Zero(controller.numTasks())),
      task_objective_residuals(VectorX::Zero(controller.numTasks())) {}

bool CommandOutput::fits(const Controller& controller) const {
  return tau.size() == controller.layout().numActuated() && qdd.size() == controller.layout().nv() &&
         wrenches.size() == controller.layout().numWrenches() && task_errors.size() == controller.numTasks();
}

void CommandOutput::copyFrom(const Command& command) {
  tau = command.tau;
  qdd = command.qdd;
  wrenches = command.wrenches;
  const std::size_t n = std::min(command.tasks.size(), static_cast<std::size_t>(task_errors.size()));
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    task_errors[i] = command.tasks[k].error;
    task_residuals[i] = command.tasks[k].residual;
    task_objective_residuals[i] = command.tasks[k].objective_residual;
  }
  status = command.status;
  iterations = command.iterations;
  solve_time_us = command.solve_time_us;
}

namespace {

template <typename Holder, VectorX Holder::*Member>
auto view() {
  return [](py::object self) { return vectorView(self.cast<const Holder&>().*Member, self); };
}

void bindTaskReport(py::module_& m) {
  py::class_<TaskReport>(m, "TaskReport", "One task's result: residual |A x - b|, error |e|, level")
      .def_readonly("name", &TaskReport::name)
      .def_readonly("level", &TaskReport::level)
      .def_readonly("residual", &TaskReport::residual)
      .def_readonly("error", &TaskReport::error)
      .def_readonly("objective_residual", &TaskReport::objective_residual)
      .def("__repr__", [](const TaskReport& t) {
        return "<hierarch.TaskReport '" + t.name + "' level " + std::to_string(t.level) + " error " +
               std::to_string(t.error) + ">";
      });
}

}  // namespace

void bindCommand(py::module_& m) {
  bindTaskReport(m);
  py::class_<Command>(m, "Command", "A control step's result (a copy: it stays as it is after later updates)")
      .def_property_readonly("tau", view<Command, &Command::tau>(), "actuated joint torques (model.num_actuated)")
      .def_property_readonly("qdd", view<Command, &Command::qdd>(), "accelerations, nv")
      .def_property_readonly("wrenches", view<Command, &Command::wrenches>(), "contact wrenches, the layout's order")
      .def_readonly("tasks", &Command::tasks)
      .def_property_readonly("status", [](const Command& c) { return toString(c.status); })
      .def_property_readonly("solved", [](const Command& c) { return isSolved(c.status); },
                             "status is optimal or limit-violated: the command is the solver's")
      .def_readonly("message", &Command::message)
      .def_readonly("iterations", &Command::iterations)
      .def_readonly("solve_time_us", &Command::solve_time_us)
      .def("task", [](const Command& c, const std::string& name) {
        for (const TaskReport& t : c.tasks)
          if (t.name == name) return t;
        throw py::key_error("no task '" + name + "' in the command");
      }, py::arg("name"))
      .def("__repr__", [](const Command& c) {
        return std::string("<hierarch.Command ") + toString(c.status) + ", " + std::to_string(c.tasks.size()) + " tasks>";
      });

  py::class_<CommandOutput>(m, "CommandOutput",
                            "Preallocated buffers for Controller.update_into (views: read them in place)")
      .def(py::init<const Controller&>(), py::arg("controller"))
      .def_property_readonly("tau", view<CommandOutput, &CommandOutput::tau>())
      .def_property_readonly("qdd", view<CommandOutput, &CommandOutput::qdd>())
      .def_property_readonly("wrenches", view<CommandOutput, &CommandOutput::wrenches>())
      .def_property_readonly("task_errors", view<CommandOutput, &CommandOutput::task_errors>(),
                             "per task, in Controller.task_names order")
      .def_property_readonly("task_residuals", view<CommandOutput, &CommandOutput::task_residuals>())
      .def_property_readonly("task_objective_residuals", view<CommandOutput, &CommandOutput::task_objective_residuals>())
      .def_property_readonly("status", [](const CommandOutput& o) { return toString(o.status); })
      .def_property_readonly("solved", [](const CommandOutput& o) { return isSolved(o.status); })
      .def_readonly("iterations", &CommandOutput::iterations)
      .def_readonly("solve_time_us", &CommandOutput::solve_time_us);
}

}  // namespace hierarch::python
