#pragma once
// Checks of the arguments Python passes to the C++ algorithms, whose Eigen
// arguments are not checked in a release build: a wrong size becomes a
// ValueError naming the argument and the size it must have, never a read
// past the end of a buffer.
#include <Eigen/Core>
#include <string>

#include "hierarch/model/data.hpp"

namespace hierarch::python {

/// ValueError "<what>: expected <expected> numbers (<meaning>), got <n>".
void requireSize(const char* what, Eigen::Index size, Eigen::Index expected, const char* meaning);
/// ValueError when `data` was not made for `model` (Data(model) of another model).
void requireDataOf(const Model& model, const Data& data);
/// A frame by name (ModelError with close names when unknown) or index (IndexError).
int frameIndexOf(const Model& model, const std::string& name);
int checkedFrameIndex(const Model& model, int index);

}  // namespace hierarch::python
