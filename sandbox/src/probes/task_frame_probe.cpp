#include "hierarch/sandbox/probes/task_frame_probe.hpp"

#include <limits>

namespace hierarch::sandbox {
namespace {

/// The task's error rows start with its position error in world axes.
bool errorIsWorldPosition(const Task& task, const ConfigNode& config) {
  if (config.get<std::string>("axes", "world") != "world") return false;
  const std::vector<int>& axes = task.selectedAxes();
  return axes.size() >= 3 && axes[0] == 0 && axes[1] == 1 && axes[2] == 2;
}

}  // namespace

TaskFrameProbe::TaskFrameProbe(Controller& controller, const SimulationWorld& world, SimulationLog& log)
    : world_(world) {
  for (int i = 0; i < controller.numTasks(); ++i) {
    const ConfigNode& config = controller.taskConfig(i);
    const std::string mode = config.get<std::string>("mode", "position");
    if (config.get<std::string>("type", "") != "cartesian" || !config.has("frame") || mode == "orientation") continue;
    TrackedTask t;
    t.task = &controller.task(i);
    t.frame = config.get<std::string>("frame");
    t.link = world.robotLink(t.frame);
    if (t.link < -1) continue;  // a frame that is no URDF link
    const std::string& name = t.task->name();
    t.pos_col = log.addColumn("pos_" + name + "_x");
    log.addColumn("pos_" + name + "_y"), log.addColumn("pos_" + name + "_z");
    if (errorIsWorldPosition(*t.task, config)) {
      t.target_col = log.addColumn("target_" + name + "_x");
      log.addColumn("target_" + name + "_y"), log.addColumn("target_" + name + "_z");
    }
    tasks_.push_back(t);
  }
}

bool TaskFrameProbe::reported(const Command& command, const std::string& task) {
  for (const TaskReport& r : command.tasks)
    if (r.name == task) return true;
  return false;
}

void TaskFrameProbe::recordInstant(const ProbeInstant& now, double* row) {
  for (const TrackedTask& t : tasks_) {
    const Vector3 p = world_.linkPose(t.link).translation;
    for (int i = 0; i < 3; ++i) row[t.pos_col + i] = p[i];
    if (t.target_col < 0) continue;
    const bool active = reported(*now.command, t.task->name());
    const VectorX& e = t.task->error();
    for (int i = 0; i < 3; ++i)
      row[t.target_col + i] = active ? p[i] + e[i] : std::numeric_limits<double>::quiet_NaN();
  }
}

void TaskFrameProbe::describeReplay(ReplayChannels& channels) const {
  for (const TrackedTask& t : tasks_) channels.tracked_tasks.push_back({t.task->name(), t.frame, t.target_col >= 0});
}

}  // namespace hierarch::sandbox
