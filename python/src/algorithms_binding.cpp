// The rigid-body algorithms on (model, data, q, ...). Each checks the sizes of
// its arguments (ValueError) and returns a view of the Data buffer it wrote
// (data.M, data.tau, ...), or a new array for the small results.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "argument_checks.hpp"
#include "array_views.hpp"
#include "bindings.hpp"
#include "hierarch/model.hpp"

namespace hierarch::python {
namespace {

using Vec = Eigen::Ref<const VectorX>;

/// Data of the right model, from its Python object.
Data& dataOf(const Model& model, py::handle data) {
  Data& d = data.cast<Data&>();
  requireDataOf(model, d);
  return d;
}

void checkQ(const Model& model, const Vec& q) { requireSize("q", q.size(), model.nq, "model.nq"); }
void checkV(const Model& model, const Vec& v, const char* what = "v") { requireSize(what, v.size(), model.nv, "model.nv"); }

/// A frame given by name or index.
int frameArg(const Model& model, py::handle frame) {
  if (py::isinstance<py::str>(frame)) return model.frameIndex(frame.cast<std::string>());
  if (py::isinstance<py::int_>(frame)) return checkedFrameIndex(model, frame.cast<int>());
  throw py::type_error("frame: expected a frame name or index");
}

ReferenceFrame referenceArg(const std::string& reference) {
  if (reference == "local") return ReferenceFrame::Local;
  if (reference == "local_world_aligned") return ReferenceFrame::LocalWorldAligned;
  throw py::value_error("reference: expected 'local' or 'local_world_aligned', got '" + reference + "'");
}

void bindKinematics(py::module_& m) {
  m.def(
      "forward_kinematics",
      [](const Model& model, py::object data, const Vec& q, std::optional<VectorX> v, std::optional<VectorX> a) {
        Data& d = dataOf(model, data);
        checkQ(model, q);
        if (a && !v) throw py::value_error("a: needs v as well");
        if (v) checkV(model, *v);
        if (a) checkV(model, *a, "a");
        if (a) forwardKinematics(model, d, q, *v, *a);
        else if (v) forwardKinematics(model, d, q, *v);
        else forwardKinematics(model, d, q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v") = py::none(), py::arg("a") = py::none(),
      "Body and frame poses (data.oMi_*, data.oMf_*), with v body velocities (data.v), with a accelerations (data.a)");
  m.def(
      "forward_kinematics_zero_acceleration",
      [](const Model& model, py::object data, const Vec& q, const Vec& v) {
        checkQ(model, q);
        checkV(model, v);
        forwardKinematicsZeroAcceleration(model, dataOf(model, data), q, v);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "Kinematics with a = 0 (for the drift terms)");
  m.def(
      "frame_placement",
      [](const Model& model, py::object data, py::handle frame) {
        return homogeneous(dataOf(model, data).oMf[frameArg(model, frame)]);
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), "4 x 4 world pose of a frame after forward_kinematics");
  m.def(
      "frame_velocity",
      [](const Model& model, py::object data, py::handle frame, const std::string& reference) {
        return Vector6(frameVelocity(model, dataOf(model, data), frameArg(model, frame), referenceArg(reference)));
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference") = "local_world_aligned",
      "[linear; angular] after forward_kinematics(q, v)");
}

void bindJacobians(py::module_& m) {
  m.def(
      "compute_joint_jacobians",
      [](const Model& model, py::object data, const Vec& q) {
        checkQ(model, q);
        computeJointJacobians(model, dataOf(model, data), q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"));
  m.def(
      "frame_jacobian",
      [](const Model& model, py::object data, py::handle frame, const std::string& reference) {
        Matrix6X J = Matrix6X::Zero(6, model.nv);
        frameJacobian(model, dataOf(model, data), frameArg(model, frame), referenceArg(reference), J);
        return J;
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference") = "local_world_aligned",
      "6 x nv [linear; angular], after compute_joint_jacobians(q)");
  m.def(
      "frame_jacobian_into",
      [](const Model& model, py::object data, py::handle frame, Eigen::Ref<Matrix6X> out, const std::string& reference) {
        requireSize("out columns", out.cols(), model.nv, "model.nv");
        frameJacobian(model, dataOf(model, data), frameArg(model, frame), referenceArg(reference), out);
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("out").noconvert(),
      py::arg("reference") = "local_world_aligned",
      "frame_jacobian into a preallocated 6 x nv float64 Fortran-ordered array (no allocation)");
  m.def(
      "frame_acceleration_drift",
      [](const Model& model, py::object data, py::handle frame, const std::string& reference) {
        return frameAccelerationDrift(model, dataOf(model, data), frameArg(model, frame), referenceArg(reference));
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference") = "local_world_aligned",
      "J_dot v, after forward_kinematics_zero_acceleration(q, v)");
}

void bindDynamics(py::module_& m) {
  m.def(
      "crba",
      [](const Model& model, py::object data, const Vec& q) {
        checkQ(model, q);
        return matrixView(crba(model, dataOf(model, data), q), data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "M(q), a view of data.M");
  m.def(
      "rnea",
      [](const Model& model, py::object data, const Vec& q, const Vec& v, const Vec& a) {
        checkQ(model, q);
        checkV(model, v);
        checkV(model, a, "a");
        return vectorView(rnea(model, dataOf(model, data), q, v, a), data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"),
      "tau = M a + h, a view of data.tau (floating base: the first 6 are the base wrench)");
  m.def(
      "nonlinear_effects",
      [](const Model& model, py::object data, const Vec& q, const Vec& v) {
        checkQ(model, q);
        checkV(model, v);
        return vectorView(nonLinearEffects(model, dataOf(model, data), q, v), data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "h(q, v), a view of data.nle");
  m.def(
      "generalized_gravity",
      [](const Model& model, py::object data, const Vec& q) {
        checkQ(model, q);
        return vectorView(generalizedGravity(model, dataOf(model, data), q), data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "g(q), a view of data.g");
  m.def(
      "forward_dynamics",
      [](const Model& model, py::object data, const Vec& q, const Vec& v, const Vec& tau) {
        checkQ(model, q);
        checkV(model, v);
        checkV(model, tau, "tau");
        Data& d = dataOf(model, data);
        if (!forwardDynamics(model, d, q, v, tau))
          throw py::value_error("forward_dynamics: M(q) is not positive definite (a massless subtree) in model '" +
                                model.name + "'");
        return vectorView(d.ddq, data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"),
      "qdd = M^-1 (tau - h), a view of data.ddq; tau has nv entries (zero on the floating base)");
  m.def(
      "kinetic_energy",
      [](const Model& model, py::object data, const Vec& q, const Vec& v) {
        checkQ(model, q);
        checkV(model, v);
        return kineticEnergy(model, dataOf(model, data), q, v);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"));
}

void bindCentroidal(py::module_& m) {
  m.def(
      "center_of_mass",
      [](const Model& model, py::object data, const Vec& q) {
        checkQ(model, q);
        return vectorView(centerOfMass(model, dataOf(model, data), q), data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "CoM in the world, a view of data.com");
  m.def(
      "jacobian_center_of_mass",
      [](const Model& model, py::object data, const Vec& q) {
        checkQ(model, q);
        return matrixView(jacobianCenterOfMass(model, dataOf(model, data), q), data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "3 x nv, a view of data.Jcom");
  m.def(
      "center_of_mass_drift",
      [](const Model& model, py::object data, const Vec& q, const Vec& v) {
        checkQ(model, q);
        checkV(model, v);
        return centerOfMassDrift(model, dataOf(model, data), q, v);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"));
  m.def(
      "centroidal_momentum_matrix",
      [](const Model& model, py::object data, const Vec& q) {
        checkQ(model, q);
        return matrixView(centroidalMomentumMatrix(model, dataOf(model, data), q), data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "A_G, 6 x nv, a view of data.Ag");
  m.def(
      "centroidal_momentum",
      [](const Model& model, py::object data, const Vec& q, const Vec& v) {
        checkQ(model, q);
        checkV(model, v);
        return centroidalMomentum(model, dataOf(model, data), q, v);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "h_G = A_G v [linear; angular about the CoM]");
  m.def(
      "centroidal_momentum_drift",
      [](const Model& model, py::object data, const Vec& q, const Vec& v) {
        checkQ(model, q);
        checkV(model, v);
        return centroidalMomentumDrift(model, dataOf(model, data), q, v);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"));
}

}  // namespace

void bindAlgorithms(py::module_& m) {
  bindKinematics(m);
  bindJacobians(m);
  bindDynamics(m);
  bindCentroidal(m);
}

}  // namespace hierarch::python
