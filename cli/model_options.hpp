#pragma once
// The --floating / --fixed choice shared by the model subcommands.
#include "command_line.hpp"
#include "hierarch/model/urdf_model_builder.hpp"

namespace hierarch::cli {

inline UrdfModelOptions::Base baseChoice(const CommandLine& cl) {
  if (cl.has("--floating") && cl.has("--fixed")) throw UsageError("--floating and --fixed exclude each other");
  if (cl.has("--floating")) return UrdfModelOptions::Base::Floating;
  if (cl.has("--fixed")) return UrdfModelOptions::Base::Fixed;
  return UrdfModelOptions::Base::Auto;
}

inline const std::string& singleUrdf(const CommandLine& cl) {
  if (cl.positional.size() != 1) throw UsageError("expects exactly one URDF file");
  return cl.positional[0];
}

}  // namespace hierarch::cli
