// hierarch.Controller: built from a YAML file, a YAML string or a dict; one
// control step per update (update returns a Command copy; update_into writes
// into preallocated CommandOutput buffers and allocates nothing); the
// run-time hierarchy calls of hierarch/problem/controller.hpp.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "command_output.hpp"
#include "python_yaml.hpp"
#include "task_handle.hpp"

namespace hierarch::python {
namespace {

using ControllerPtr = std::unique_ptr<Controller>;

ControllerOverrides overridesOf(const std::optional<std::string>& solver, const std::optional<std::string>& qp) {
  ControllerOverrides o;
  if (solver) o.solver = *solver;
  if (qp) o.qp = *qp;
  return o;
}

/// Task index by name (ConfigError listing the known tasks when unknown).
int taskIndexOf(Controller& c, const std::string& name) {
  c.task(name);
  return c.taskIndex(name);
}

void bindConstruction(py::class_<Controller, ControllerPtr>& cls) {
  cls.def_static(
      "from_file",
      [](const std::string& path, std::optional<std::string> solver, std::optional<std::string> qp) {
        return Controller::fromFile(path, overridesOf(solver, qp));
      },
      py::arg("path"), py::arg("solver") = py::none(), py::arg("qp") = py::none(),
      "Builds the controller a YAML configuration describes (docs/config.md); solver/qp override the file's types. "
      "Raises ConfigError (file:line: item: what), ModelError or RegistryError");
  cls.def_static(
      "from_yaml",
      [](const std::string& text, const std::string& name, std::optional<std::string> solver,
         std::optional<std::string> qp) {
        return Controller::fromConfig(ConfigNode::loadString(text, name), overridesOf(solver, qp));
      },
      py::arg("text"), py::arg("name") = "<string>", py::arg("solver") = py::none(), py::arg("qp") = py::none(),
      "From YAML text; `name` names it in messages and its directory resolves relative paths");
  cls.def_static(
      "from_dict",
      [](py::dict config, std::optional<std::string> base_dir, std::optional<std::string> solver,
         std::optional<std::string> qp) {
        const std::string source = base_dir ? *base_dir + "/<dict>" : "<dict>";
        return Controller::fromConfig(toConfigNode(config, source), overridesOf(solver, qp));
      },
      py::arg("config"), py::arg("base_dir") = py::none(), py::arg("solver") = py::none(), py::arg("qp") = py::none(),
      "From a dict shaped like the YAML file; relative paths (robot.urdf) resolve against base_dir "
      "(default: the working directory); messages give lines of hierarch.to_yaml(config)");
}

void bindStep(py::class_<Controller, ControllerPtr>& cls) {
  cls.def(
      "update", [](Controller& c, const RobotState& state, double t) { return Command(c.update(state, t)); },
      py::arg("state"), py::arg("t"),
      "One control step at time t: a Command (tau, qdd, wrenches, tasks, status). Never raises for a bad state: "
      "the status says invalid-state");
  cls.def(
      "update_into",
      [](Controller& c, const RobotState& state, double t, CommandOutput& out) {
        if (!out.fits(c))
          throw py::value_error("out: made for another task list or layout (" + std::to_string(out.task_errors.size()) +
                                " tasks; the controller has " + std::to_string(c.numTasks()) +
                                "): make a new hierarch.CommandOutput(controller)");
        out.copyFrom(c.update(state, t));
        return isSolved(out.status);
      },
      py::arg("state"), py::arg("t"), py::arg("out"),
      "update() into preallocated buffers; returns whether the step is solved. Allocates nothing in C++");
  cls.def_property_readonly("last_command", [](const Controller& c) { return Command(c.lastCommand()); });
}

void bindProperties(py::class_<Controller, ControllerPtr>& cls) {
  cls.def_property_readonly("model", [](const Controller& c) { return Model(c.model()); }, "a copy of the model");
  cls.def_property_readonly("control_period", &Controller::controlPeriod);
  cls.def_property_readonly("initial_state", [](const Controller& c) { return RobotState(c.initialState()); });
  cls.def_property_readonly("warnings", &Controller::warnings, "what the solver does not honour of this configuration");
  cls.def_property_readonly("solver_type", [](const Controller& c) { return std::string(c.solver().type()); });
  cls.def_property_readonly("task_names", &Controller::taskNames);
  cls.def_property_readonly("num_tasks", &Controller::numTasks);
  cls.def("task_index", &Controller::taskIndex, py::arg("name"), "-1 when absent");
  cls.def_property_readonly("nv", [](const Controller& c) { return c.layout().nv(); });
  cls.def_property_readonly("num_actuated", [](const Controller& c) { return c.layout().numActuated(); });
  cls.def_property_readonly("actuated_offset", [](const Controller& c) { return c.layout().actuatedOffset(); },
                            "tau[k] acts on velocity coordinate actuated_offset + k");
  cls.def_property_readonly("num_wrenches", [](const Controller& c) { return c.layout().numWrenches(); });
  cls.def_property_readonly("contact_names", [](const Controller& c) {
    std::vector<std::string> names;
    for (const ContactVariable& v : c.layout().contacts()) names.push_back(v.name);
    return names;
  });
  cls.def_property_readonly("constraint_names", [](Controller& c) {
    std::vector<std::string> names;
    for (int k = 0; k < c.numConstraints(); ++k) names.push_back(c.constraint(k).name());
    return names;
  });
  cls.def(
      "task", [](Controller& c, const std::string& name) { return TaskHandle(c, name); }, py::arg("name"),
      py::keep_alive<0, 1>(), "A handle on the task called `name` (ConfigError when there is none)");
}

void bindStructure(py::class_<Controller, ControllerPtr>& cls) {
  cls.def(
      "add_task", [](Controller& c, py::dict config, int level) { c.addTask(toConfigNode(config, "<dict>"), level); },
      py::arg("config"), py::arg("level") = -1, "A task from its dict (as in `tasks:`), at once");
  cls.def("remove_task", &Controller::removeTask, py::arg("name"));
  cls.def("set_task_level", &Controller::setTaskLevel, py::arg("name"), py::arg("level"));
  cls.def("set_task_weight", &Controller::setTaskWeight, py::arg("name"), py::arg("weight"));
  cls.def("set_constraint_enabled", &Controller::setConstraintEnabled, py::arg("name"), py::arg("enabled"));
}

void bindHierarchy(py::class_<Controller, ControllerPtr>& cls) {
  cls.def("levels", &Controller::levels, "the hierarchy in force, task names level by level, highest first");
  cls.def("set_hierarchy", &Controller::setHierarchy, py::arg("levels"), py::arg("t"), py::arg("duration") = 0.0);
  cls.def(
      "insert_task",
      [](Controller& c, py::dict config, int level, double t, double duration) {
        c.insertTask(toConfigNode(config, "<dict>"), level, t, duration);
      },
      py::arg("config"), py::arg("level"), py::arg("t"), py::arg("duration") = 0.0,
      "Creates a task from its dict into `level` (-1: a new lowest one) and brings it in over the duration");
  cls.def("insert_task", py::overload_cast<const std::string&, double, double>(&Controller::insertTask),
          py::arg("name"), py::arg("t"), py::arg("duration") = 0.0, "Brings a deleted task back");
  cls.def("delete_task", &Controller::deleteTask, py::arg("name"), py::arg("t"), py::arg("duration") = 0.0);
  cls.def("is_deleted", py::overload_cast<const std::string&>(&Controller::isDeleted, py::const_), py::arg("name"));
  cls.def("ramp_weight", &Controller::rampWeight, py::arg("name"), py::arg("weight"), py::arg("t"),
          py::arg("duration") = 0.0);
  cls.def(
      "ramp_target",
      [](Controller& c, const std::string& name, const Eigen::Ref<const VectorX>& target, double t, double duration) {
        c.rampTarget(name, target, t, duration);
      },
      py::arg("name"), py::arg("target"), py::arg("t"), py::arg("duration") = 0.0);
  cls.def("set_priority", &Controller::setPriority, py::arg("task_i"), py::arg("task_j"), py::arg("alpha"),
          py::arg("t"), py::arg("duration") = 0.0, "GHC's alpha_ij (alpha_ji = 1 - alpha); False without alphas");
  cls.def_property_readonly("has_priority_matrix", &Controller::hasPriorityMatrix);
  cls.def(
      "priority",
      [](Controller& c, const std::string& i, const std::string& j) { return c.priority(taskIndexOf(c, i), taskIndexOf(c, j)); },
      py::arg("task_i"), py::arg("task_j"), "alpha_ij in force at the last update (NaN without alphas)");
  cls.def(
      "priority_target",
      [](Controller& c, const std::string& i, const std::string& j) {
        return c.priorityTarget(taskIndexOf(c, i), taskIndexOf(c, j));
      },
      py::arg("task_i"), py::arg("task_j"));
  cls.def(
      "last_priority_change", [](Controller& c, const std::string& i) { return c.lastPriorityChange(taskIndexOf(c, i)); },
      py::arg("task"));
}

}  // namespace

void bindController(py::module_& m) {
  py::class_<Controller, ControllerPtr> cls(m, "Controller", "Tasks, constraints and a hierarchy solver (docs/config.md)");
  bindConstruction(cls);
  bindStep(cls);
  bindProperties(cls);
  bindStructure(cls);
  bindHierarchy(cls);
}

}  // namespace hierarch::python
