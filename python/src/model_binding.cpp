// hierarch.Model (built from a URDF), its bodies and frames, and the
// configuration-space functions (neutral, random, integrate).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <random>

#include "argument_checks.hpp"
#include "array_views.hpp"
#include "bindings.hpp"
#include "hierarch/model/add_frame.hpp"
#include "hierarch/model/configuration.hpp"
#include "hierarch/model/urdf_model_builder.hpp"

namespace hierarch::python {
namespace {

UrdfModelOptions urdfOptions(const std::string& base, const std::vector<std::string>& sensor_joints,
                             const std::string& mimic_joints) {
  UrdfModelOptions options;
  if (mimic_joints == "reject") options.mimic_joints = UrdfModelOptions::MimicJoints::Reject;
  else if (mimic_joints == "independent") options.mimic_joints = UrdfModelOptions::MimicJoints::Independent;
  else throw py::value_error("mimic_joints: expected 'reject' or 'independent', got '" + mimic_joints + "'");
  if (base == "auto") options.base = UrdfModelOptions::Base::Auto;
  else if (base == "fixed") options.base = UrdfModelOptions::Base::Fixed;
  else if (base == "floating") options.base = UrdfModelOptions::Base::Floating;
  else throw py::value_error("base: expected 'auto', 'fixed' or 'floating', got '" + base + "'");
  options.sensor_joints = sensor_joints;
  return options;
}

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::Root: return "root";
    case JointType::FreeFlyer: return "free-flyer";
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::Fixed: return "fixed";
  }
  return "?";
}

template <typename Item>
std::vector<std::string> namesOf(const std::vector<Item>& items) {
  std::vector<std::string> names;
  for (const Item& item : items) names.push_back(item.name);
  return names;
}

void bindBodyAndFrame(py::module_& m) {
  py::class_<Body>(m, "Body", "A body of the tree with the joint that connects it to its parent")
      .def_readonly("name", &Body::name)
      .def_readonly("joint_name", &Body::joint_name)
      .def_readonly("parent", &Body::parent)
      .def_property_readonly("joint_type", [](const Body& b) { return jointTypeName(b.joint); })
      .def_readonly("idx_q", &Body::idx_q)
      .def_readonly("idx_v", &Body::idx_v)
      .def_readonly("nq", &Body::nq)
      .def_readonly("nv", &Body::nv)
      .def_property_readonly("placement", [](const Body& b) { return homogeneous(b.placement); })
      .def_property_readonly("mass", [](const Body& b) { return b.inertia.mass; })
      .def("__repr__", [](const Body& b) { return "<hierarch.Body '" + b.name + "' joint '" + b.joint_name + "'>"; });
  py::class_<Frame>(m, "Frame", "An operational frame on a body (every URDF link, and frames declared in a config)")
      .def_readonly("name", &Frame::name)
      .def_readonly("body", &Frame::body)
      .def_property_readonly("placement", [](const Frame& f) { return homogeneous(f.placement); },
                             "4 x 4 pose in the body frame")
      .def("__repr__", [](const Frame& f) { return "<hierarch.Frame '" + f.name + "' on body " + std::to_string(f.body) + ">"; });
}

void bindConfigurationFunctions(py::module_& m) {
  m.def("neutral_configuration", &neutralConfiguration, py::arg("model"),
        "Base at the origin (identity orientation), joints at 0 clamped into their limits");
  m.def(
      "random_configuration",
      [](const Model& model, unsigned seed) {
        std::mt19937 rng(seed);
        return randomConfiguration(model, rng);
      },
      py::arg("model"), py::arg("seed") = 0u, "Joints uniform within their limits; a random unit base quaternion");
  m.def(
      "integrate",
      [](const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& v, double dt) {
        requireSize("q", q.size(), model.nq, "model.nq");
        requireSize("v", v.size(), model.nv, "model.nv");
        VectorX out(model.nq);
        integrate(model, q, v, dt, out);
        return out;
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("dt"), "q (+) v dt on the configuration manifold");
}

}  // namespace

void bindModel(py::module_& m) {
  bindBodyAndFrame(m);
  py::class_<Model>(m, "Model", "The rigid-body model: bodies in topological order, frames, limits")
      .def_static(
          "from_urdf",
          [](const std::string& path, const std::string& base, const std::vector<std::string>& sensor_joints,
             const std::string& mimic_joints) {
            return buildModelFromUrdfFile(path, urdfOptions(base, sensor_joints, mimic_joints));
          },
          py::arg("path"), py::arg("base") = "auto", py::arg("sensor_joints") = std::vector<std::string>{},
          py::arg("mimic_joints") = "reject",
          "base: 'auto' (fixed when the root link is 'world'), 'fixed' or 'floating'; sensor_joints: fixed joints "
          "kept (F/T sensors); mimic_joints: 'reject' (a file with <mimic> joints is a ModelError) or "
          "'independent'. Raises ModelError")
      .def_static(
          "from_urdf_string",
          [](const std::string& xml, const std::string& base, const std::vector<std::string>& sensor_joints,
             const std::string& mimic_joints, const std::string& source_name) {
            return buildModelFromUrdfString(xml, urdfOptions(base, sensor_joints, mimic_joints), source_name);
          },
          py::arg("xml"), py::arg("base") = "auto", py::arg("sensor_joints") = std::vector<std::string>{},
          py::arg("mimic_joints") = "reject", py::arg("source_name") = "<string>")
      .def(
          "add_frame",
          [](Model& model, const std::string& name, const std::string& parent, const Eigen::Ref<const VectorX>& xyz,
             const Eigen::Ref<const VectorX>& rpy) {
            requireSize("xyz", xyz.size(), 3, "position in the parent frame");
            requireSize("rpy", rpy.size(), 3, "roll, pitch, yaw");
            return addFrame(model, name, parent, Transform(rotationFromRollPitchYaw(rpy), xyz));
          },
          py::arg("name"), py::arg("parent"), py::arg("xyz") = Vector3::Zero().eval(),
          py::arg("rpy") = Vector3::Zero().eval(),
          "Adds a frame at (xyz, rpy) in frame `parent` (a link); returns its index. Make Data(model) after it")
      .def_readonly("name", &Model::name)
      .def_readonly("source", &Model::source)
      .def_property_readonly("base", [](const Model& model) { return model.base == BaseType::Floating ? "floating" : "fixed"; })
      .def_readonly("nq", &Model::nq)
      .def_readonly("nv", &Model::nv)
      .def_property_readonly("num_actuated", &Model::numActuated)
      .def_property_readonly("actuated_offset", &Model::actuatedOffset)
      .def_property_readonly("num_bodies", &Model::numBodies)
      .def_property_readonly("num_frames", &Model::numFrames)
      .def_property(
          "gravity", [](const Model& model) { return VectorX(model.gravity); },
          [](Model& model, const Eigen::Ref<const VectorX>& g) {
            requireSize("gravity", g.size(), 3, "world axes, m/s^2");
            model.gravity = g;
          })
      .def_readonly("bodies", &Model::bodies)
      .def_readonly("frames", &Model::frames)
      .def_property_readonly("frame_names", [](const Model& model) { return namesOf(model.frames); })
      .def_property_readonly("body_names", [](const Model& model) { return namesOf(model.bodies); })
      .def_readonly("velocity_names", &Model::velocity_names)
      .def_readonly("lower_position", &Model::lower_position)
      .def_readonly("upper_position", &Model::upper_position)
      .def_readonly("velocity_limit", &Model::velocity_limit)
      .def_readonly("effort_limit", &Model::effort_limit)
      .def("has_frame", &Model::hasFrame, py::arg("name"))
      .def("frame_index", &Model::frameIndex, py::arg("name"), "raises ModelError (with close names) when unknown")
      .def("joint_body_index", &Model::jointBodyIndex, py::arg("joint_name"))
      .def("total_mass", &Model::totalMass)
      .def("__repr__", [](const Model& model) {
        return "<hierarch.Model '" + model.name + "' " + (model.base == BaseType::Floating ? "floating" : "fixed") +
               " base, nq " + std::to_string(model.nq) + ", nv " + std::to_string(model.nv) + ", " +
               std::to_string(model.numFrames()) + " frames>";
      });
  bindConfigurationFunctions(m);
}

}  // namespace hierarch::python
