#pragma once
// What the sandbox reads from a controller configuration's `tasks` list
// before (or beside) the controller itself: the task names in file order, a
// task's scalar key (e.g. its `frame`), the frame of the first Cartesian task.
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"

namespace hierarch::sandbox {

/// Every task's `name`, in the order of the configuration.
std::vector<std::string> configTaskNames(const ConfigNode& controller);
/// The scalar `key` of the task named `task` ("" when absent).
std::string configTaskKey(const ConfigNode& controller, const std::string& task, const std::string& key);
/// The `frame` of the first task of type cartesian ("" when none).
std::string firstCartesianFrame(const ConfigNode& controller);

}  // namespace hierarch::sandbox
