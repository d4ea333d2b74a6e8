#pragma once
// The plugin registry as the command line uses it: what went wrong while
// loading the plugins (a library that failed to load, a type registered twice)
// is printed on stderr as warnings, once, before a command uses a plugin.
#include "hierarch/registry/plugin_registry.hpp"

namespace hierarch::cli {

/// PluginRegistry::global(), its loadErrors() printed as "warning: ..." lines
/// on stderr the first time.
PluginRegistry& pluginRegistry();

}  // namespace hierarch::cli
