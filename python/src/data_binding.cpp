// hierarch.Data: every buffer the algorithms write, as numpy views without
// copies (read-only; each keeps the Data alive). The views always show the
// latest values: an algorithm writes into the same memory.
#include "argument_checks.hpp"
#include "array_views.hpp"
#include "bindings.hpp"

namespace hierarch::python {
namespace {

/// A read-only property returning a view of one Data member.
template <typename Class, typename Member>
void viewProperty(Class& cls, const char* name, Member member, const char* doc) {
  cls.def_property_readonly(
      name,
      [member](py::object self) {
        const Data& data = self.cast<const Data&>();
        const auto& value = data.*member;
        using Value = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<Value, VectorX> || std::is_same_v<Value, Vector3>) {
          return vectorView(value, self);
        } else {
          return matrixView(value, self);
        }
      },
      doc);
}

}  // namespace

void bindData(py::module_& m) {
  py::class_<Data> cls(m, "Data", "The buffers of the rigid-body algorithms, sized once from a Model");
  cls.def(py::init<const Model&>(), py::arg("model"));
  viewProperty(cls, "M", &Data::M, "joint-space inertia matrix (crba), nv x nv");
  viewProperty(cls, "tau", &Data::tau, "rnea output, nv");
  viewProperty(cls, "nle", &Data::nle, "nonlinear effects h(q, v) = C v + g, nv");
  viewProperty(cls, "g", &Data::g, "generalised gravity, nv");
  viewProperty(cls, "ddq", &Data::ddq, "forward-dynamics output, nv");
  viewProperty(cls, "com", &Data::com, "centre of mass, world");
  viewProperty(cls, "Jcom", &Data::Jcom, "CoM Jacobian, 3 x nv, world axes");
  viewProperty(cls, "Ag", &Data::Ag, "centroidal momentum matrix, 6 x nv, [linear; angular about the CoM]");
  viewProperty(cls, "J", &Data::J, "joint motion subspaces, world frame at the world origin, 6 x nv");
  cls.def_property_readonly(
      "oMi_rotation", [](py::object self) { return rotationsView(self.cast<const Data&>().oMi, self); },
      "body rotations in the world, num_bodies x 3 x 3");
  cls.def_property_readonly(
      "oMi_translation", [](py::object self) { return translationsView(self.cast<const Data&>().oMi, self); },
      "body positions in the world, num_bodies x 3");
  cls.def_property_readonly(
      "oMf_rotation", [](py::object self) { return rotationsView(self.cast<const Data&>().oMf, self); },
      "frame rotations in the world, num_frames x 3 x 3");
  cls.def_property_readonly(
      "oMf_translation", [](py::object self) { return translationsView(self.cast<const Data&>().oMf, self); },
      "frame positions in the world, num_frames x 3");
  cls.def_property_readonly(
      "v", [](py::object self) { return rowsView(self.cast<const Data&>().v, self); },
      "body spatial velocities [linear; angular], body frame, num_bodies x 6");
  cls.def_property_readonly(
      "a", [](py::object self) { return rowsView(self.cast<const Data&>().a, self); },
      "body spatial accelerations (no gravity), body frame, num_bodies x 6");
  cls.def_property_readonly(
      "f", [](py::object self) { return rowsView(self.cast<const Data&>().f, self); },
      "body forces transmitted by the joints (rnea), num_bodies x 6");
}

}  // namespace hierarch::python
