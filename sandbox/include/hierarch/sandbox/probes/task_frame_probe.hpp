#pragma once
// Where each Cartesian task's frame is and where its target is, at t: for
// every `cartesian` task in mode position or pose on a URDF link,
// pos_<task>_{x,y,z} (the frame's origin, world, from Bullet) and, when the
// task's error is its position error in world axes (`axes: world`, the three
// position rows selected), target_<task>_{x,y,z} = position + error (the
// task's error is reference minus current: the target the controller tracked
// at t, ramps and trajectories included). The target columns are NaN while
// the task is out of the hierarchy. For the replay page's paths and target
// markers; no metrics.
#include <string>
#include <vector>

#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::sandbox {

class TaskFrameProbe : public Probe {
 public:
  TaskFrameProbe(Controller& controller, const SimulationWorld& world, SimulationLog& log);
  void recordInstant(const ProbeInstant& now, double* row) override;
  void describeReplay(ReplayChannels& channels) const override;

 private:
  struct TrackedTask {
    const Task* task = nullptr;
    std::string frame;
    int link = -1;
    int pos_col = -1;     ///< x; y and z follow
    int target_col = -1;  ///< x; y and z follow; -1: no target columns
  };
  /// Whether the command reports the task (it is in the hierarchy at t).
  static bool reported(const Command& command, const std::string& task);
  const SimulationWorld& world_;
  std::vector<TrackedTask> tasks_;
};

}  // namespace hierarch::sandbox
