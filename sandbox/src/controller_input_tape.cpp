#include "hierarch/sandbox/controller_input_tape.hpp"

namespace hierarch::sandbox {

void ControllerInputTape::reserve(int steps, int nq, int nv, int num_actuated) {
  times_.clear();
  iterations_.clear();
  force_begin_.clear();
  forces_.clear();
  times_.reserve(steps);
  iterations_.reserve(steps);
  force_begin_.reserve(steps);
  forces_.reserve(static_cast<std::size_t>(steps) * 4);
  q_.resize(nq, steps);
  v_.resize(nv, steps);
  tau_.resize(num_actuated, steps);
}

void ControllerInputTape::beginStep(double t, const RobotState& state) {
  const int k = numSteps();
  if (k >= q_.cols()) {  // past the reserve: grow (allocates; not the sandbox's case)
    const int cols = 2 * static_cast<int>(q_.cols()) + 1;
    q_.conservativeResize(q_.rows() > 0 ? q_.rows() : state.q.size(), cols);
    v_.conservativeResize(v_.rows() > 0 ? v_.rows() : state.v.size(), cols);
    tau_.conservativeResize(tau_.rows(), cols);
  }
  times_.push_back(t);
  force_begin_.push_back(static_cast<int>(forces_.size()));
  q_.col(k) = state.q;
  v_.col(k) = state.v;
}

void ControllerInputTape::endStep(const Command& command) {
  const int k = numSteps() - 1;
  if (tau_.rows() != command.tau.size()) tau_.conservativeResize(command.tau.size(), tau_.cols());
  tau_.col(k) = command.tau;
  iterations_.push_back(command.iterations);
}

void ControllerInputTape::readState(int k, RobotState& state) const {
  state.q = q_.col(k);
  state.v = v_.col(k);
}

double RecordingForceSource::normalContactForce(int robot_link, int object) const {
  const double f = live_.normalContactForce(robot_link, object);
  tape_.appendForce(f);
  return f;
}

void TapeForceSource::beginStep(int k) {
  step_ = k;
  next_ = tape_.forceBegin(k);
  overrun_ = false;
}

bool TapeForceSource::endStep() {
  const bool matched = step_ >= 0 && !overrun_ && next_ == tape_.forceEnd(step_);
  if (!matched) ++mismatched_;
  return matched;
}

double TapeForceSource::normalContactForce(int, int) const {
  if (step_ < 0 || next_ >= tape_.forceEnd(step_)) {
    overrun_ = true;
    return 0.0;
  }
  return tape_.force(next_++);
}

}  // namespace hierarch::sandbox
