// `hierarch._sandbox`: the Bullet sandbox for Python (hierarch.sandbox,
// docs/python.md): run a scenario file and read its metrics, or step a
// SimulationWorld and a controller from a Python loop. Model and RobotState
// are the types of `hierarch._hierarch` (pybind11 shares them between modules).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "argument_checks.hpp"
#include "array_views.hpp"
#include "hierarch/sandbox/bullet_dynamics_oracle.hpp"
#include "hierarch/sandbox/simulation_runner.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::python {
namespace {

namespace py = pybind11;
using sandbox::SimulationWorld;

/// The world and the torque vector set_torques copies numpy's torques into
/// (SimulationWorld::setTorques takes a VectorX: this keeps the step free of
/// allocations).
struct World {
  World(const Model& model, const std::string& urdf, const sandbox::SimulationOptions& options)
      : model(model), world(model, urdf, options), torques(VectorX::Zero(model.numActuated())) {}
  const Model& model;
  SimulationWorld world;
  VectorX torques;
};

void checkState(const Model& model, const RobotState& state) {
  requireSize("state.q", state.q.size(), model.nq, "model.nq");
  requireSize("state.v", state.v.size(), model.nv, "model.nv");
}

sandbox::RunResult runScenarioFiles(const std::string& path, const std::string& solver, const std::string& out_dir,
                                    double duration, bool plots) {
  sandbox::RunOptions options;
  options.solver = solver;
  options.out_dir = out_dir;
  options.duration = duration;
  options.plots = plots;
  py::gil_scoped_release release;
  return sandbox::runScenario(path, options);
}

void bindWorld(py::module_& m) {
  py::class_<World>(m, "World", "Bullet's multibody world with the robot of a model (torque control)")
      .def(py::init([](const Model& model, const std::string& urdf, double period, bool gravity, double friction) {
             sandbox::SimulationOptions options;
             options.period = period;
             options.gravity = gravity;
             options.robot_friction = friction;
             return std::make_unique<World>(model, urdf, options);
           }),
           py::arg("model"), py::arg("urdf"), py::arg("period") = 0.001, py::arg("gravity") = true,
           py::arg("robot_friction") = 0.8, py::keep_alive<1, 2>(),
           "model: the controller's model (Controller.model); urdf: the file it was built from")
      .def("set_state", [](World& w, const RobotState& s) { checkState(w.model, s); w.world.setRobotState(s); },
           py::arg("state"))
      .def("read_state", [](const World& w, RobotState& s) { checkState(w.model, s); w.world.readRobotState(s); },
           py::arg("state"), "writes q and v into the state (sized nq, nv)")
      .def(
          "set_torques",
          [](World& w, py::handle tau_argument) {
            // Not Eigen::Ref nor array_t: their casters allocate at every call.
            py::object converted;
            const Eigen::Map<const VectorX> tau = vectorArgument(tau_argument, converted);
            requireSize("tau", tau.size(), w.model.numActuated(), "model.num_actuated");
            w.torques = tau;
            w.world.setTorques(w.torques);
          },
          py::arg("tau"), "actuated joint torques for the next step")
      .def("step", [](World& w) { w.world.step(); }, "one Bullet step of `period`")
      .def_property_readonly("time", [](const World& w) { return w.world.time(); })
      .def_property_readonly("period", [](const World& w) { return w.world.period(); })
      .def(
          "link_pose",
          [](const World& w, const std::string& frame) {
            const int link = w.world.robotLink(frame);
            if (link < -1) throw py::value_error("link_pose: no URDF link '" + frame + "' in the world's robot");
            return homogeneous(w.world.linkPose(link));
          },
          py::arg("frame"), "4 x 4 world pose of a URDF link, from Bullet");
}

void bindOracle(py::module_& m) {
  using sandbox::BulletDynamicsOracle;
  auto checkQ = [](const Model& model, const VectorX& q) { requireSize("q", q.size(), model.nq, "model.nq"); };
  auto checkV = [](const Model& model, const VectorX& v, const char* what) {
    requireSize(what, v.size(), model.nv, "model.nv");
  };
  struct Oracle {
    Oracle(const Model& m, const std::string& urdf) : model(m), oracle(m, urdf) {}
    const Model& model;
    BulletDynamicsOracle oracle;
  };
  py::class_<Oracle>(m, "DynamicsOracle",
                     "Bullet's articulated-body algorithm on the same URDF: an independent check of the SDK's dynamics")
      .def(py::init<const Model&, const std::string&>(), py::arg("model"), py::arg("urdf"), py::keep_alive<1, 2>())
      .def(
          "mass_matrix",
          [checkQ](Oracle& o, const VectorX& q) {
            checkQ(o.model, q);
            return o.oracle.massMatrix(q);
          },
          py::arg("q"))
      .def(
          "forward_dynamics",
          [checkQ, checkV](Oracle& o, const VectorX& q, const VectorX& v, const VectorX& tau, bool gravity) {
            checkQ(o.model, q);
            checkV(o.model, v, "v");
            checkV(o.model, tau, "tau");
            return o.oracle.forwardDynamics(q, v, tau, gravity);
          },
          py::arg("q"), py::arg("v"), py::arg("tau"), py::arg("gravity") = true);
}

void bindRun(py::module_& m) {
  py::class_<sandbox::RunResult>(m, "RunFiles", "Where a run wrote its outputs (hierarch.sandbox.RunResult reads them)")
      .def_readonly("out_dir", &sandbox::RunResult::out_dir)
      .def_readonly("log_csv", &sandbox::RunResult::log_csv)
      .def_readonly("events_csv", &sandbox::RunResult::events_csv)
      .def_readonly("metrics_json", &sandbox::RunResult::metrics_json)
      .def_readonly("plots", &sandbox::RunResult::plots)
      .def_property_readonly("events",
                             [](const sandbox::RunResult& r) {
                               std::vector<std::pair<double, std::string>> events;
                               for (const auto& e : r.events) events.emplace_back(e.time, e.text);
                               return events;
                             })
      .def_readonly("failed_steps", &sandbox::RunResult::failed_steps)
      .def_readonly("first_failure", &sandbox::RunResult::first_failure);
  m.def("run_scenario_files", &runScenarioFiles, py::arg("path"), py::arg("solver"), py::arg("out_dir"),
        py::arg("duration"), py::arg("plots"));
}

}  // namespace
}  // namespace hierarch::python

PYBIND11_MODULE(_sandbox, m) {
  m.doc() = "Hierarch's Bullet sandbox (see hierarch.sandbox)";
  pybind11::module_::import("hierarch._hierarch");  // Model, RobotState
  hierarch::python::bindWorld(m);
  hierarch::python::bindOracle(m);
  hierarch::python::bindRun(m);
}
