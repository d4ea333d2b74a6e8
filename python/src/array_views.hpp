#pragma once
// numpy arrays that look into memory owned by a C++ object (Data's buffers, a
// RobotState's q and v, a CommandOutput's vectors): no copy, and the array
// keeps its owner alive (its `base`). The memory must not move while the
// array lives: Data, RobotState and CommandOutput never resize their buffers
// after construction except through an explicit assignment from Python.
#include <pybind11/numpy.h>

#include <vector>

#include "hierarch/spatial/transform.hpp"

namespace hierarch::python {

namespace py = pybind11;

/// A column vector as a 1-D array.
py::array vectorView(VectorX& x, py::handle owner, bool writeable);
py::array vectorView(const VectorX& x, py::handle owner);
/// A fixed-size vector (e.g. Data::com).
py::array vectorView(const Vector3& x, py::handle owner);
/// A column-major matrix as a 2-D array (Fortran strides).
py::array matrixView(const double* data, py::ssize_t rows, py::ssize_t cols, py::handle owner);
template <typename Matrix>
py::array matrixView(const Matrix& m, py::handle owner) {
  return matrixView(m.data(), m.rows(), m.cols(), owner);
}

/// The rotations (n x 3 x 3) or translations (n x 3) of a vector of
/// Transforms, strided over the vector's elements.
py::array rotationsView(const std::vector<Transform>& poses, py::handle owner);
py::array translationsView(const std::vector<Transform>& poses, py::handle owner);
/// A vector of fixed-size vectors (Data::v, a, f) as an n x 6 array.
py::array rowsView(const std::vector<Vector6>& rows, py::handle owner);

/// A vector argument read without a copy when it is a contiguous float64
/// numpy array (then nothing is allocated); anything else array-like is
/// converted into `converted`, which must outlive the returned map.
/// TypeError when it is not array-like.
Eigen::Map<const VectorX> vectorArgument(py::handle x, py::object& converted);

/// A pose as a 4 x 4 homogeneous matrix (a copy).
py::array homogeneous(const Transform& pose);

}  // namespace hierarch::python
