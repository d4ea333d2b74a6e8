#include "hierarch/qp/qp_options_reader.hpp"

namespace hierarch {

void readQpOptions(const ConfigNode& node, QpOptions& options) {
  if (!node.valid()) return;
  options.max_iterations = node.boundedInt("max_iterations", options.max_iterations, 1, kMaxQpIterations);
  options.tolerance = node.get<double>("tolerance", options.tolerance);
  if (!(options.tolerance > 0.0)) node.failAt("tolerance", "must be positive");
}

}  // namespace hierarch
