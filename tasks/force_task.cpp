// Force task on any frame: the force the frame exerts on its environment along
// a fixed world direction n, regulated to a reference F_ref. The measured force
// F comes through setMeasurement() every period (a wrist F/T sensor, the
// contact force of a simulator); without one, F = 0.
//
// One row: J = n^T J_lin(frame) (world-aligned), drift n^T (Jdot v)_lin,
// error e = F_ref - F (N).
//  * Acceleration solvers (weighted, hqp, ghc, tsid) see an admittance:
//      xdd* = Kp e - Kd n^T v + Ki int(e)
//    with Kp in (m/s^2)/N: the frame accelerates along n while it pushes too
//    little, and stops when the force is reached.
//  * The Jacobian-transpose solver (ghc-quasistatic) applies the task wrench
//      w* = F_ref + force_kp e + force_ki int(e)
//    along n (feed-forward of the reference plus force feedback).
//
// YAML: frame, direction: [x y z] (world axes, normalised; where the frame
//       pushes, e.g. [0, 0, -1] to press down on a table), target: F_ref in N
//       (default 0), kp (default 0.02), kd (default 10), ki (default 0),
//       integral_limit, force_kp (default 0), force_ki (default 0), weight.
#include <cmath>

#include "hierarch/model/frame_jacobian.hpp"
#include "task_factories.hpp"

namespace hierarch::tasks {
namespace {

class ForceTask final : public MotionTask {
 public:
  explicit ForceTask(const TaskSetup& setup) : MotionTask(setup, 1), jacobian6_(6, setup.model.nv) {
    const ConfigNode& c = setup.config;
    frame_ = frameOfTask(setup);
    const VectorX d = c.vector("direction", 3);
    if (!d.allFinite() || d.norm() < 1e-9) c.failAt("direction", "must be a non-zero vector [x y z]");
    direction_ = d.normalized();
    target_ = c.get<double>("target", 0.0);
    if (!std::isfinite(target_)) c.failAt("target", "must be a finite force in N");
    // Gains in force units: an admittance Kp in (m/s^2)/N, a velocity damping Kd in 1/s.
    const VectorX kp = c.has("kp") ? VectorX(MotionTask::kp()) : VectorX::Constant(1, 0.02);
    const VectorX kd = c.has("kd") ? VectorX(MotionTask::kd()) : VectorX::Constant(1, 10.0);
    setGains(kp, kd);
    force_kp_ = c.get<double>("force_kp", 0.0);
    force_ki_ = c.get<double>("force_ki", 0.0);
    if (!(force_kp_ >= 0.0)) c.failAt("force_kp", "must be non-negative");
    if (!(force_ki_ >= 0.0)) c.failAt("force_ki", "must be non-negative");
  }

  const char* type() const override { return "force"; }

  int targetSize() const override { return 1; }
  bool setTarget(const Eigen::Ref<const VectorX>& t) override {
    if (t.size() != 1 || !std::isfinite(t[0])) return false;
    target_ = t[0];
    return true;
  }
  VectorX target() const override { return VectorX::Constant(1, target_); }

  int measurementSize() const override { return 1; }
  bool setMeasurement(const Eigen::Ref<const VectorX>& m) override {
    if (m.size() != 1 || !std::isfinite(m[0])) return false;
    measured_ = m[0];
    return true;
  }

  void desiredWrench(const ControlContext& ctx, Eigen::Ref<VectorX> wrench) const override {
    (void)ctx;
    const double e = target_ - measured_;
    wrench[0] = target_ + force_kp_ * e + force_ki_ * integral()[0];
  }

 protected:
  void evaluate(const ControlContext& ctx, Eigen::Ref<MatrixX> jacobian, Eigen::Ref<VectorX> drift,
                Eigen::Ref<VectorX> error) override {
    frameJacobian(ctx.model, ctx.data, frame_, ReferenceFrame::LocalWorldAligned, jacobian6_);
    const Vector6 drift6 = frameAccelerationDrift(ctx.model, ctx.data, frame_, ReferenceFrame::LocalWorldAligned);
    jacobian.row(0).noalias() = direction_.transpose() * jacobian6_.topRows<3>();
    drift[0] = direction_.dot(drift6.head<3>());
    error[0] = target_ - measured_;
  }

 private:
  int frame_ = 0;
  Vector3 direction_ = -Vector3::UnitZ();
  double target_ = 0.0, measured_ = 0.0;
  double force_kp_ = 0.0, force_ki_ = 0.0;
  Matrix6X jacobian6_;
};

}  // namespace

std::unique_ptr<Task> makeForceTask(const TaskSetup& setup) { return std::make_unique<ForceTask>(setup); }

}  // namespace hierarch::tasks
