#include "argument_checks.hpp"

#include <pybind11/pybind11.h>

namespace hierarch::python {

namespace py = pybind11;

void requireSize(const char* what, Eigen::Index size, Eigen::Index expected, const char* meaning) {
  if (size != expected)
    throw py::value_error(std::string(what) + ": expected " + std::to_string(expected) + " numbers (" + meaning +
                          "), got " + std::to_string(size));
}

void requireDataOf(const Model& model, const Data& data) {
  if (static_cast<int>(data.oMi.size()) != model.numBodies() || static_cast<int>(data.oMf.size()) != model.numFrames() ||
      data.M.rows() != model.nv)
    throw py::value_error("data: made for another model (" + std::to_string(data.oMi.size()) + " bodies, " +
                          std::to_string(data.oMf.size()) + " frames, nv " + std::to_string(data.M.rows()) +
                          "; model '" + model.name + "' has " + std::to_string(model.numBodies()) + ", " +
                          std::to_string(model.numFrames()) + ", " + std::to_string(model.nv) +
                          "): make it with hierarch.Data(model)");
}

int frameIndexOf(const Model& model, const std::string& name) { return model.frameIndex(name); }

int checkedFrameIndex(const Model& model, int index) {
  if (index < 0 || index >= model.numFrames())
    throw py::index_error("frame index " + std::to_string(index) + " out of range: model '" + model.name + "' has " +
                          std::to_string(model.numFrames()) + " frames");
  return index;
}

}  // namespace hierarch::python
