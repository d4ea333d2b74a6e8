#pragma once
// Everything a closed-loop run fed its controller, period by period, so that
// the run can be replayed through Controller::update alone, without Bullet
// (ControllerReplay, docs/performance.md "Controller replay"): the robot
// state read at each instant (q, v, bit for bit), the normal contact forces
// the director and the force tasks read from Bullet (in the order they were
// read), and, to check the replay, the torques the controller returned and
// its QP iterations. The scenario's timeline, state machine and trajectories
// are not recorded: they are functions of time and of these forces, and the
// replay runs them again.
#include <vector>

#include "hierarch/problem/command.hpp"
#include "hierarch/problem/robot_state.hpp"
#include "hierarch/sandbox/normal_force_source.hpp"

namespace hierarch::sandbox {

class ControllerInputTape {
 public:
  /// Sizes the tape for `steps` periods (recording does not allocate within
  /// them, unless a period reads more forces than the first one did).
  void reserve(int steps, int nq, int nv, int num_actuated);
  /// Starts period k (k = numSteps()) at time t with the state read.
  void beginStep(double t, const RobotState& state);
  void appendForce(double force) { forces_.push_back(force); }
  /// Ends the period with the controller's command.
  void endStep(const Command& command);

  int numSteps() const { return static_cast<int>(times_.size()); }
  int nq() const { return static_cast<int>(q_.rows()); }
  int nv() const { return static_cast<int>(v_.rows()); }
  double time(int k) const { return times_[k]; }
  /// Copies the state of period k into `state` (sized once, then no allocation).
  void readState(int k, RobotState& state) const;
  auto torques(int k) const { return tau_.col(k); }
  int iterations(int k) const { return iterations_[k]; }
  /// The forces read during period k: [forceBegin(k), forceBegin(k + 1)).
  int forceBegin(int k) const { return force_begin_[k]; }
  int forceEnd(int k) const { return k + 1 < numSteps() ? force_begin_[k + 1] : static_cast<int>(forces_.size()); }
  double force(int i) const { return forces_[i]; }

 private:
  std::vector<double> times_;
  MatrixX q_, v_, tau_;
  std::vector<int> iterations_;
  std::vector<int> force_begin_;
  std::vector<double> forces_;
};

/// Reads the forces from a live source (the world) and appends them to a tape.
class RecordingForceSource : public NormalForceSource {
 public:
  RecordingForceSource(const NormalForceSource& live, ControllerInputTape& tape) : live_(live), tape_(tape) {}
  double normalContactForce(int robot_link, int object) const override;

 private:
  const NormalForceSource& live_;
  ControllerInputTape& tape_;
};

/// Plays a tape's forces back in the order they were recorded. A replay that
/// reads more forces in a period than the run did gets zeros and is counted
/// (a replay that diverged from its run, e.g. a scenario edited since).
class TapeForceSource : public NormalForceSource {
 public:
  explicit TapeForceSource(const ControllerInputTape& tape) : tape_(tape) {}
  /// Positions the playback at period k.
  void beginStep(int k);
  /// Ends period k; returns whether it read exactly the forces its run read.
  bool endStep();
  double normalContactForce(int robot_link, int object) const override;
  int mismatchedSteps() const { return mismatched_; }

 private:
  const ControllerInputTape& tape_;
  int step_ = -1;
  mutable int next_ = 0;
  mutable bool overrun_ = false;  ///< a read past the period's recorded forces
  int mismatched_ = 0;
};

}  // namespace hierarch::sandbox
