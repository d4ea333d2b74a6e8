#include "array_views.hpp"

namespace hierarch::python {
namespace {

constexpr py::ssize_t kDouble = sizeof(double);

py::array readOnly(py::array a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

}  // namespace

py::array vectorView(VectorX& x, py::handle owner, bool writeable) {
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(x.size())}, {kDouble}, x.data(), owner);
  return writeable ? a : readOnly(a);
}

py::array vectorView(const VectorX& x, py::handle owner) {
  return vectorView(const_cast<VectorX&>(x), owner, false);
}

py::array vectorView(const Vector3& x, py::handle owner) {
  return readOnly(py::array(py::dtype::of<double>(), {py::ssize_t{3}}, {kDouble}, x.data(), owner));
}

py::array matrixView(const double* data, py::ssize_t rows, py::ssize_t cols, py::handle owner) {
  return readOnly(py::array(py::dtype::of<double>(), {rows, cols}, {kDouble, kDouble * rows}, data, owner));
}

py::array rotationsView(const std::vector<Transform>& poses, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(poses.size());
  const py::ssize_t stride = sizeof(Transform);
  // Matrix3 is column-major: R(i, j) lies at i + 3 j.
  const double* first = poses.empty() ? nullptr : poses.front().rotation.data();
  return readOnly(py::array(py::dtype::of<double>(), {n, py::ssize_t{3}, py::ssize_t{3}},
                            {stride, kDouble, 3 * kDouble}, first, owner));
}

py::array translationsView(const std::vector<Transform>& poses, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(poses.size());
  const py::ssize_t stride = sizeof(Transform);
  const double* first = poses.empty() ? nullptr : poses.front().translation.data();
  return readOnly(py::array(py::dtype::of<double>(), {n, py::ssize_t{3}}, {stride, kDouble}, first, owner));
}

py::array rowsView(const std::vector<Vector6>& rows, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  const double* first = rows.empty() ? nullptr : rows.front().data();
  return readOnly(py::array(py::dtype::of<double>(), {n, py::ssize_t{6}},
                            {static_cast<py::ssize_t>(sizeof(Vector6)), kDouble}, first, owner));
}

Eigen::Map<const VectorX> vectorArgument(py::handle x, py::object& converted) {
  using Contiguous = py::array_t<double, py::array::c_style>;
  if (!py::isinstance<Contiguous>(x)) {
    converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
    if (!converted) throw py::type_error("expected an array of numbers");
    x = converted;
  }
  const auto a = py::reinterpret_borrow<Contiguous>(x);
  return Eigen::Map<const VectorX>(a.data(), a.size());
}

py::array homogeneous(const Transform& pose) {
  py::array_t<double> h({4, 4});
  auto m = h.mutable_unchecked<2>();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m(i, j) = (i == 3) ? (j == 3 ? 1.0 : 0.0) : (j == 3 ? pose.translation[i] : pose.rotation(i, j));
  return std::move(h);
}

}  // namespace hierarch::python
