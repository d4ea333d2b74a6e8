#pragma once
// Factories of the tasks in this plugin (one per file), registered by tasks_plugin.cpp.
#include <memory>

#include "hierarch/problem/task.hpp"

namespace hierarch::tasks {

std::unique_ptr<Task> makeCartesianTask(const TaskSetup& setup);
std::unique_ptr<Task> makePostureTask(const TaskSetup& setup);
std::unique_ptr<Task> makeComTask(const TaskSetup& setup);
std::unique_ptr<Task> makeMomentumTask(const TaskSetup& setup);
std::unique_ptr<Task> makeWrenchTask(const TaskSetup& setup);
std::unique_ptr<Task> makeForceTask(const TaskSetup& setup);

}  // namespace hierarch::tasks
