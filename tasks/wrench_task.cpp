// Contact wrench task on the wrench variables of one contact:
//   w = w_ref + Kp (w_ref - w_measured) + Ki int(w_ref - w_measured)
// The feedback terms act only when the state carries measured wrenches.
//
// YAML: contact: name, component: wrench|normal (normal: the local z force
//       only, one row), target: w_ref (contact dimension, or 1 for normal),
//       kp, ki (default 0), axes: local|world (default local: the contact
//       frame's axes, the wrench variables themselves; world: the wrench in
//       world axes, moment about the frame origin — rows [R 0; 0 R] of the
//       selected components, recomputed every update; not with normal).
// With tsid's force distribution (momentum) a wrench task is a set-point of
// the distribution (docs/solvers.md).
#include "hierarch/config/closest_name.hpp"
#include "task_factories.hpp"

namespace hierarch::tasks {
namespace {

int contactIndex(const TaskSetup& setup) {
  const std::string name = setup.config.get<std::string>("contact");
  const int index = setup.layout.findContact(name);
  if (index < 0) {
    std::vector<std::string> known;
    for (const ContactVariable& c : setup.layout.contacts()) known.push_back(c.name);
    setup.config.failAt("contact", "unknown contact '" + name + "'" + closestNameSuffix(name, known) +
                                       " (contacts are declared by 'contact' constraints)");
  }
  return index;
}

int dimensionOf(const TaskSetup& setup, int contact) {
  const std::string component = setup.config.get<std::string>("component", "wrench");
  if (component == "normal") return 1;
  if (component != "wrench") setup.config.failAt("component", "expected wrench or normal, got '" + component + "'");
  return setup.layout.contacts()[contact].dimension;
}

class WrenchTask final : public Task {
 public:
  WrenchTask(const TaskSetup& setup, int contact, int dim)
      : Task(setup, dim), n_(dim), contact_(setup.layout.contacts()[contact]) {
    // The normal force is component 2 (local z) of a point or planar contact.
    first_ = n_ == 1 ? 2 : 0;
    target_ = setup.config.vector("target", n_, VectorX::Zero(n_));
    kp_ = setup.config.vector("kp", n_, VectorX::Zero(n_));
    ki_ = setup.config.vector("ki", n_, VectorX::Zero(n_));
    integral_ = VectorX::Zero(n_);
    full_error_ = VectorX::Zero(n_);
    const std::string axes = setup.config.get<std::string>("axes", "local");
    if (axes == "world") world_ = true;
    else if (axes != "local") setup.config.failAt("axes", "expected local or world, got '" + axes + "'");
    if (world_ && n_ == 1) setup.config.failAt("axes", "component normal is the local z force; with axes: world use component: wrench and a selection");
    measured_ = VectorX::Zero(n_);
    A_.setZero();
    const std::vector<int>& rows = selectedAxes();
    for (int r = 0; r < dimension(); ++r) A_(r, contact_.offset + first_ + rows[r]) = 1.0;
  }

  const char* type() const override { return "wrench"; }
  bool isWrenchTask() const override { return true; }
  int targetSize() const override { return n_; }
  bool setTarget(const Eigen::Ref<const VectorX>& t) override {
    if (t.size() != n_ || !t.allFinite()) return false;
    target_ = t;
    return true;
  }
  VectorX target() const override { return target_; }
  void reset() override { integral_.setZero(); }

  void update(const ControlContext& ctx) override {
    const int offset = contact_.offset - ctx.layout.wrenchOffset() + first_;
    const std::vector<int>& sel = selectedAxes();
    if (world_) {  // rows: the selected components of [R 0; 0 R] w_local
      const Matrix3& R = ctx.data.oMf[contact_.frame].rotation;
      for (int r = 0; r < dimension(); ++r) {
        const int k = sel[r], block = k / 3, axis = k % 3;
        for (int j = 0; j < 3; ++j) A_(r, contact_.offset + 3 * block + j) = R(axis, j);
      }
    }
    if (ctx.state.measured_wrenches.size() == ctx.layout.numWrenches()) {
      measured_ = ctx.state.measured_wrenches.segment(offset, n_);
      if (world_) {
        const Matrix3& R = ctx.data.oMf[contact_.frame].rotation;
        measured_.head<3>() = R * measured_.head<3>().eval();
        if (n_ == 6) measured_.tail<3>() = R * measured_.tail<3>().eval();
      }
      full_error_ = target_ - measured_;
    } else {
      full_error_.setZero();
    }
    integral_ += full_error_ * ctx.dt;
    for (int r = 0; r < dimension(); ++r) {
      const int k = sel[r];
      b_[r] = target_[k] + kp_[k] * full_error_[k] + ki_[k] * integral_[k];
      error_[r] = full_error_[k];
    }
  }

 private:
  int n_;
  int first_ = 0;
  bool world_ = false;
  ContactVariable contact_;
  VectorX target_, kp_, ki_, integral_, full_error_, measured_;
};

}  // namespace

std::unique_ptr<Task> makeWrenchTask(const TaskSetup& setup) {
  const int contact = contactIndex(setup);
  return std::make_unique<WrenchTask>(setup, contact, dimensionOf(setup, contact));
}

}  // namespace hierarch::tasks
