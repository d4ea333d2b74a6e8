#pragma once
// Factories of the tasks in this plugin (one per file), registered by tasks_plugin.cpp.
#include <memory>

#include "hierarch/model/model_error.hpp"
#include "hierarch/problem/task.hpp"

namespace hierarch::tasks {

/// The model frame named by the task's `frame` key (a ConfigError at that key when unknown).
inline int frameOfTask(const TaskSetup& setup) {
  const std::string frame = setup.config.get<std::string>("frame");
  try {
    return setup.model.frameIndex(frame);
  } catch (const ModelError& e) {
    setup.config.failAt("frame", e.what());
  }
}

std::unique_ptr<Task> makeCartesianTask(const TaskSetup& setup);
std::unique_ptr<Task> makePostureTask(const TaskSetup& setup);
std::unique_ptr<Task> makeComTask(const TaskSetup& setup);
std::unique_ptr<Task> makeMomentumTask(const TaskSetup& setup);
std::unique_ptr<Task> makeWrenchTask(const TaskSetup& setup);
std::unique_ptr<Task> makeForceTask(const TaskSetup& setup);

}  // namespace hierarch::tasks
