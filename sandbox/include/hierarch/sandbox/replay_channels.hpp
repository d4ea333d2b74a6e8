#pragma once
// What the probes tell the replay page about their log columns (scene.json,
// docs/replay.md): which columns carry the robot's configuration, which scene
// objects have per-link contact columns, which task frames have position and
// target columns. Filled by Probe::describeReplay after the probes are built.
#include <string>
#include <vector>

namespace hierarch::sandbox {

struct ReplayChannels {
  /// Floating base: the 7 q columns [x y z qx qy qz qw] of the base (empty for a fixed base).
  std::vector<std::string> base_columns;
  /// URDF joint name and its q column, for every one-coordinate joint.
  std::vector<std::pair<std::string, std::string>> joint_columns;
  /// Scene objects with contact_<object>_<k>_{fx,fy,fz,px,py,pz}, k < contact_slots.
  std::vector<std::string> contact_objects;
  int contact_slots = 0;
  /// A task frame with pos_<task>_{x,y,z} (and target_<task>_{x,y,z} when has_target).
  struct TrackedTask {
    std::string task, frame;
    bool has_target = false;
  };
  std::vector<TrackedTask> tracked_tasks;
};

}  // namespace hierarch::sandbox
