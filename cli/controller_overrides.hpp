#pragma once
// --solver and --qp: the command line's overrides of the configuration's
// solver and QP backend types, checked against the registry here so that a
// mistyped name is blamed on the command line, not on a line of the YAML.
#include <string>
#include <vector>

#include "command_line.hpp"
#include "hierarch/problem/controller.hpp"

namespace hierarch::cli {

/// Throws UsageError "OPTION: unknown KIND type 'x' (did you mean 'y'?); known
/// KIND types: ..." when `value` is not in `known`.
void checkRegisteredType(const std::string& option, const std::string& kind, const std::string& value,
                         const std::vector<std::string>& known);

/// The --solver and --qp options of `cl` (when given), each checked against the registry.
ControllerOverrides controllerOverrides(const CommandLine& cl);

}  // namespace hierarch::cli
