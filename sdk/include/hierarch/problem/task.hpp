#pragma once
// A task asks the decision vector x for A x = b, "at best": how well, and at
// what priority against other tasks, is the hierarchy solver's business.
// Tasks never know which solver uses them.
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/control_context.hpp"

namespace hierarch {

/// What a task factory receives.
struct TaskSetup {
  const Model& model;
  const VariableLayout& layout;
  ConfigNode config;  ///< The task's own YAML node; report unknown keys.
  std::string name;
  double dt = 0.001;
};

class Task {
 public:
  /// Reads the keys common to all tasks: `weight` (default 1) and
  /// `selection` (a 0/1 mask over the full task dimension, default all 1).
  Task(const TaskSetup& setup, int full_dimension);
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const std::string& name() const { return name_; }
  virtual const char* type() const = 0;

  int fullDimension() const { return full_dimension_; }
  /// Rows after selection.
  int dimension() const { return static_cast<int>(selected_.size()); }
  const std::vector<int>& selectedAxes() const { return selected_; }

  double weight() const { return weight_; }
  /// Throws ConfigError (naming the task) for a negative or non-finite weight.
  void setWeight(double weight);

  /// True for tasks on contact wrenches only (no acceleration rows).
  virtual bool isWrenchTask() const { return false; }

  /// Recomputes A, b and the error for this control instant. Must not allocate.
  virtual void update(const ControlContext& ctx) = 0;

  /// dimension() x layout.size()
  const MatrixX& matrix() const { return A_; }
  const VectorX& vector() const { return b_; }
  /// Task error of the selected rows (reference minus current), for logs and metrics.
  const VectorX& error() const { return error_; }

  /// Clears integral terms and other memory (e.g. when the task is inserted).
  virtual void reset() {}

  /// Set by the Controller before each update: true while the task is
  /// deleted or the hierarchy around it changes (its insertion or deletion,
  /// a priority transition or weight ramp involving it). A task with integral
  /// terms then holds them (anti-windup: the task cannot act as posed, and
  /// its error there is not its own), unless configured with
  /// `integral_in_transitions: keep`. Must not allocate.
  virtual void setHierarchyChanging(bool /*changing*/) {}

  /// Size of the vector setTarget() takes (each task type documents its
  /// encoding, e.g. a Cartesian pose is [x y z qx qy qz qw]); 0: no target.
  virtual int targetSize() const { return 0; }
  /// Sets the reference. Returns false (and changes nothing) when the size is
  /// wrong or an entry is not finite. Must not allocate.
  virtual bool setTarget(const Eigen::Ref<const VectorX>& target) {
    (void)target;
    return false;
  }
  /// The current reference, in setTarget's encoding.
  virtual VectorX target() const { return VectorX(); }

  /// Size of the sensor reading setMeasurement() takes; 0: the task uses no
  /// measurement (e.g. a force task takes the measured force along its
  /// direction, 1 number).
  virtual int measurementSize() const { return 0; }
  /// Feeds the task's sensor reading for the next update (the caller's loop
  /// provides it every period). Returns false (and changes nothing) when the
  /// task takes no measurement, the size is wrong or an entry is not finite.
  /// Must not allocate.
  virtual bool setMeasurement(const Eigen::Ref<const VectorX>& measurement) {
    (void)measurement;
    return false;
  }

 protected:
  const std::vector<int>& selected() const { return selected_; }
  // A level switch under `level_switches: references` steers b_ for one
  // solve and restores it (solution_blend.hpp).
  friend class SolutionBlend;
  MatrixX A_;
  VectorX b_;
  VectorX error_;

 private:
  std::string name_;
  int full_dimension_;
  double weight_ = 1.0;
  std::vector<int> selected_;
};

/// A task on accelerations: J qdd = xdd* - Jdot v with the PID law
///   xdd* = xdd_ref + Kp e + Kd (xd_ref - J v) + Ki int(e),
/// where e is the task error (reference minus current, in task space).
/// Gains read from `kp`, `kd`, `ki` (scalar or per axis), `integral_limit`.
class MotionTask : public Task {
 public:
  /// gain_maps: a `kp`, `kd` or `ki` given as a YAML map is left to the derived
  /// task (e.g. per joint name; the defaults stand until it calls setGains);
  /// otherwise a map is a configuration error.
  MotionTask(const TaskSetup& setup, int full_dimension, bool gain_maps = false);

  void update(const ControlContext& ctx) final;
  void reset() override { integral_.setZero(); }
  void setHierarchyChanging(bool changing) override { integral_held_ = changing && hold_in_transitions_; }
  /// Whether the last update held the integral (see Task::setHierarchyChanging).
  bool integralHeld() const { return integral_held_; }

  /// Feed-forward velocity and acceleration of the reference (full dimension).
  void setReferenceVelocity(const Eigen::Ref<const VectorX>& velocity) { velocity_ref_ = velocity; }
  void setReferenceAcceleration(const Eigen::Ref<const VectorX>& acceleration) { acceleration_ref_ = acceleration; }
  /// kp and kd: fullDimension() finite, non-negative entries each; throws
  /// ConfigError (naming the task and the gain) otherwise, changing nothing.
  void setGains(const Eigen::Ref<const VectorX>& kp, const Eigen::Ref<const VectorX>& kd);
  const VectorX& kp() const { return kp_; }
  const VectorX& kd() const { return kd_; }

  /// Full-dimension Jacobian J (rows x nv) and drift of the last update.
  const MatrixX& jacobian() const { return jacobian_; }
  const VectorX& drift() const { return drift_; }

  /// The task wrench a Jacobian-transpose (quasi-static) formulation applies
  /// through J^T on the selected rows, for the state of the last update. By
  /// default the task's PID seen as a virtual spring-damper,
  ///   w* = Kp e + Kd (xd_ref - J v) + Ki int(e);
  /// a force task returns its force reference with its force feedback.
  /// `wrench` has dimension() entries. Must not allocate.
  virtual void desiredWrench(const ControlContext& ctx, Eigen::Ref<VectorX> wrench) const;

 protected:
  /// Fills the full-dimension Jacobian, drift Jdot v and error e = ref - x.
  virtual void evaluate(const ControlContext& ctx, Eigen::Ref<MatrixX> jacobian, Eigen::Ref<VectorX> drift,
                        Eigen::Ref<VectorX> error) = 0;

 private:
  VectorX kp_, kd_, ki_, integral_limit_;
  VectorX velocity_ref_, acceleration_ref_;
  VectorX integral_;
  bool hold_in_transitions_ = true, integral_held_ = false;
  MatrixX jacobian_;
  VectorX drift_, full_error_, desired_;

 protected:
  /// Integral of the full-dimension error (clamped by integral_limit).
  const VectorX& integral() const { return integral_; }
  const VectorX& referenceVelocity() const { return velocity_ref_; }
  const VectorX& ki() const { return ki_; }
};

}  // namespace hierarch
