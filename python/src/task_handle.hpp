#pragma once
// A task of a Controller, named: every call looks the task up again, so that
// a handle outlives the task's removal safely (ConfigError "no task ...").
#include <string>

#include "hierarch/problem/controller.hpp"

namespace hierarch::python {

class TaskHandle {
 public:
  /// Throws ConfigError (with the known tasks) when there is no such task.
  TaskHandle(Controller& controller, std::string name);
  Task& task() const { return controller_->task(name_); }
  /// The task as a motion task; TypeError for a wrench task.
  MotionTask& motionTask() const;
  Controller& controller() const { return *controller_; }
  const std::string& name() const { return name_; }

 private:
  Controller* controller_;
  std::string name_;
};

}  // namespace hierarch::python
