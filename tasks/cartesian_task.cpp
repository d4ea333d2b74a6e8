// Cartesian task on any frame: position (3), orientation (3, log-map error) or
// full pose (6), with axes in the world (default) or in the frame itself.
// In local axes the rows are the world equation seen in the frame's axes,
// R^T (J qdd + Jdot v) = R^T xdd*, so that `selection` picks the frame's axes.
//
// YAML: frame, mode: position|orientation|pose, axes: world|local,
//       target: [x y z] | [qx qy qz qw] | [x y z qx qy qz qw]
//       (default: the frame's pose at the first update, i.e. hold),
//       plus the MotionTask gains and the Task keys weight and selection.
#include <Eigen/Geometry>

#include "hierarch/model/frame_jacobian.hpp"
#include "hierarch/spatial/lie_group.hpp"
#include "task_factories.hpp"

namespace hierarch::tasks {
namespace {

enum class Mode { Position, Orientation, Pose };

Mode parseMode(const ConfigNode& c) {
  const std::string mode = c.get<std::string>("mode", "position");
  if (mode == "position") return Mode::Position;
  if (mode == "orientation") return Mode::Orientation;
  if (mode == "pose") return Mode::Pose;
  c.failAt("mode", "expected position, orientation or pose, got '" + mode + "'");
}

int dimensionOf(Mode m) { return m == Mode::Pose ? 6 : 3; }

class CartesianTask final : public MotionTask {
 public:
  CartesianTask(const TaskSetup& setup, Mode mode)
      : MotionTask(setup, dimensionOf(mode)), mode_(mode), jacobian6_(6, setup.model.nv) {
    const ConfigNode& c = setup.config;
    frame_ = frameOfTask(setup);
    const std::string axes = c.get<std::string>("axes", "world");
    if (axes != "world" && axes != "local") c.failAt("axes", "expected world or local, got '" + axes + "'");
    local_axes_ = axes == "local";
    if (c.has("target")) {
      const VectorX t = c.vector("target", targetSize());
      if (!setTarget(t)) c.failAt("target", "not a valid target (a quaternion must not be zero)");
      have_target_ = true;
    }
  }

  const char* type() const override { return "cartesian"; }

  int targetSize() const override { return mode_ == Mode::Position ? 3 : (mode_ == Mode::Orientation ? 4 : 7); }

  bool setTarget(const Eigen::Ref<const VectorX>& t) override {
    if (t.size() != targetSize() || !t.allFinite()) return false;
    if (mode_ != Mode::Orientation) target_.translation = t.head<3>();
    if (mode_ != Mode::Position) {
      const Eigen::Vector4d q = t.tail<4>();
      if (q.norm() < 1e-9) return false;
      target_.rotation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
    }
    have_target_ = true;
    return true;
  }

  VectorX target() const override {
    VectorX t(targetSize());
    const Eigen::Quaterniond q(target_.rotation);
    if (mode_ == Mode::Position) t = target_.translation;
    if (mode_ == Mode::Orientation) t << q.x(), q.y(), q.z(), q.w();
    if (mode_ == Mode::Pose) t << target_.translation, q.x(), q.y(), q.z(), q.w();
    return t;
  }

 protected:
  void evaluate(const ControlContext& ctx, Eigen::Ref<MatrixX> jacobian, Eigen::Ref<VectorX> drift,
                Eigen::Ref<VectorX> error) override {
    const Transform& pose = ctx.data.oMf[frame_];
    if (!have_target_) {
      target_ = pose;  // hold where we are
      have_target_ = true;
    }
    frameJacobian(ctx.model, ctx.data, frame_, ReferenceFrame::LocalWorldAligned, jacobian6_);
    const Vector6 drift6 = frameAccelerationDrift(ctx.model, ctx.data, frame_, ReferenceFrame::LocalWorldAligned);
    Vector6 error6;
    error6.head<3>() = target_.translation - pose.translation;
    error6.tail<3>() = log3(target_.rotation * pose.rotation.transpose());  // world-frame rotation error
    const int first = mode_ == Mode::Orientation ? 3 : 0;
    const int n = dimensionOf(mode_);
    jacobian = jacobian6_.middleRows(first, n);
    drift = drift6.segment(first, n);
    error = error6.segment(first, n);
    if (local_axes_) {
      // The same equations seen in the frame's axes, so that `selection`
      // picks the frame's own axes.
      const Matrix3 rt = pose.rotation.transpose();
      for (int block = 0; block < n; block += 3) {
        jacobian.middleRows(block, 3).noalias() = rt * jacobian6_.middleRows(first + block, 3);
        drift.segment<3>(block) = rt * drift.segment<3>(block);
        error.segment<3>(block) = rt * error.segment<3>(block);
      }
    }
  }

 private:
  Mode mode_;
  int frame_ = 0;
  bool local_axes_ = false;
  bool have_target_ = false;
  Transform target_;
  Matrix6X jacobian6_;
};

}  // namespace

std::unique_ptr<Task> makeCartesianTask(const TaskSetup& setup) {
  return std::make_unique<CartesianTask>(setup, parseMode(setup.config));
}

}  // namespace hierarch::tasks
