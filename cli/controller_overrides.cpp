#include "controller_overrides.hpp"

#include <algorithm>

#include "hierarch/config/closest_name.hpp"
#include "plugin_warnings.hpp"

namespace hierarch::cli {

void checkRegisteredType(const std::string& option, const std::string& kind, const std::string& value,
                         const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), value) != known.end()) return;
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  throw UsageError(option + ": unknown " + kind + " type '" + value + "'" + closestNameSuffix(value, known) +
                   "; known " + kind + " types: " + (list.empty() ? "none" : list));
}

ControllerOverrides controllerOverrides(const CommandLine& cl) {
  ControllerOverrides overrides;
  overrides.solver = cl.option("--solver", "");
  overrides.qp = cl.option("--qp", "");
  if (!overrides.solver.empty())
    checkRegisteredType("--solver", "solver", overrides.solver, pluginRegistry().solverTypes());
  if (!overrides.qp.empty())
    checkRegisteredType("--qp", "QP backend", overrides.qp, pluginRegistry().qpBackendTypes());
  return overrides;
}

}  // namespace hierarch::cli
