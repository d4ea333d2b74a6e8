#include "plugin_warnings.hpp"

#include <cstdio>

namespace hierarch::cli {

PluginRegistry& pluginRegistry() {
  static PluginRegistry& registry = [] () -> PluginRegistry& {
    PluginRegistry& r = PluginRegistry::global();
    for (const std::string& problem : r.loadErrors()) std::fprintf(stderr, "warning: %s\n", problem.c_str());
    return r;
  }();
  return registry;
}

}  // namespace hierarch::cli
