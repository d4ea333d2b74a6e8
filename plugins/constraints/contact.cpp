// contact: a rigid contact at a frame. Declares the contact (its wrench, 3 or
// 6 components, becomes a variable) and keeps the frame still:
//   J_c qdd + Jdot_c v = -kp e - kd J_c v                 (GHC eq. 2 with xdd = 0)
// in the frame's LOCAL axes, J_c the first 3 (point) or all 6 (planar) rows of
// the local frame Jacobian. e is how far the frame drifted from where it was
// at the first update: [R^T (p - p0); log3(R0^T R)] (Baumgarte stabilisation,
// off by default: kp = kd = 0).
//
// Run-time switch (Constraint::setEnabled, YAML `enabled`, default true):
// disabled, the same rows pin the contact's wrench to zero instead, w = 0
// (the frame is free: before a contact is made). Same row count, so the
// layout and the solver's sizes do not change; no allocation. Enabling again
// takes the Baumgarte reference anew (where the frame is at the next update).
#include <memory>
#include <string>
#include <vector>

#include "constraint_config_reading.hpp"
#include "constraint_factories.hpp"
#include "hierarch/spatial/lie_group.hpp"

namespace hierarch::constraints {
namespace {

class Contact final : public Constraint {
 public:
  explicit Contact(const ConstraintSetup& setup) : Constraint(setup), jacobian_(6, setup.model.nv) {
    const ConfigNode config = namedConfig(setup);
    frame_ = readFrame(setup.model, config, "frame");
    const std::string kind = config.get<std::string>("contact_type");
    if (kind == "point") {
      dimension_ = 3;
    } else if (kind == "planar") {
      dimension_ = 6;
    } else {
      config.failAt("contact_type", "expected 'point' or 'planar', got '" + kind + "'");
    }
    contact_name_ = config.get<std::string>("contact_name", setup.name);
    if (contact_name_.empty()) config.failAt("contact_name", "must not be empty");
    kp_ = config.get<double>("kp", 0.0);
    kd_ = config.get<double>("kd", 0.0);
    if (!(kp_ >= 0.0) || !std::isfinite(kp_)) config.failAt("kp", "must be a non-negative number");
    if (!(kd_ >= 0.0) || !std::isfinite(kd_)) config.failAt("kd", "must be a non-negative number");
    enabled_ = config.get<bool>("enabled", true);
  }

  bool setEnabled(bool enabled) override {
    if (enabled && !enabled_) has_reference_ = false;
    enabled_ = enabled;
    return true;
  }
  bool enabled() const override { return enabled_; }

  const char* type() const override { return "contact"; }

  std::vector<ContactDeclaration> declaredContacts() const override {
    return {ContactDeclaration{contact_name_, frame_, dimension_}};
  }

  void setup(const VariableLayout& layout) override {
    resize(dimension_, 0, layout.size());
    jacobian_.setZero(6, layout.nv());
    const int index = layout.findContact(contact_name_);
    wrench_offset_ = index >= 0 ? layout.contacts()[index].offset : -1;
  }

  void update(const ControlContext& ctx) override {
    const int nv = ctx.layout.nv();
    A_eq_.setZero();
    if (!enabled_) {  // w = 0
      for (int r = 0; r < dimension_; ++r) A_eq_(r, wrench_offset_ + r) = 1.0;
      b_eq_.setZero();
      return;
    }
    frameJacobian(ctx.model, ctx.data, frame_, ReferenceFrame::Local, jacobian_);
    A_eq_.leftCols(nv) = jacobian_.topRows(dimension_);
    Vector6 rhs = -frameAccelerationDrift(ctx.model, ctx.data, frame_, ReferenceFrame::Local);
    const Transform& pose = ctx.data.oMf[frame_];
    if (!has_reference_) {
      reference_ = pose;
      has_reference_ = true;
    }
    if (kd_ > 0.0) rhs -= kd_ * frameVelocity(ctx.model, ctx.data, frame_, ReferenceFrame::Local);
    if (kp_ > 0.0) {
      Vector6 error;
      error.head<3>() = pose.rotation.transpose() * (pose.translation - reference_.translation);
      error.tail<3>() = log3(reference_.rotation.transpose() * pose.rotation);
      rhs -= kp_ * error;
    }
    b_eq_ = rhs.head(dimension_);
  }

 private:
  int frame_ = 0;
  int dimension_ = 6;
  std::string contact_name_;
  double kp_ = 0.0, kd_ = 0.0;
  bool has_reference_ = false;
  bool enabled_ = true;
  int wrench_offset_ = -1;
  Transform reference_;
  Matrix6X jacobian_;
};

}  // namespace

std::unique_ptr<Constraint> makeContact(const ConstraintSetup& setup) { return std::make_unique<Contact>(setup); }

}  // namespace hierarch::constraints
