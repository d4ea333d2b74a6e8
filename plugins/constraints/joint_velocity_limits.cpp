// joint-velocity-limits: |v + qdd dt| <= vmax over one control period dt
// (GHC §III.B, qdot_{k+1} = qdot_k + dt qdd_k; the b_jv bounds of §V.A):
//   (-vmax - v) / dt <= qdd <= (vmax - v) / dt
// vmax from the URDF, or from `limit` (a number for every joint, a list of one
// per actuated joint, or a map joint -> limit). One row per joint with a
// finite limit; the free flyer gets none. A joint already faster than its
// limit is asked to slow down by at most `braking_acceleration` per second.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "constraint_config_reading.hpp"
#include "constraint_factories.hpp"

namespace hierarch::constraints {
namespace {

class JointVelocityLimits final : public Constraint {
 public:
  explicit JointVelocityLimits(const ConstraintSetup& setup) : Constraint(setup) {
    const ConfigNode config = namedConfig(setup);
    const Model& model = setup.model;
    const VectorX limit = readJointLimits(model, config, "limit", model.velocity_limit);
    braking_ = readJointLimits(model, config, "braking_acceleration", VectorX::Constant(model.nv, kDefaultBraking));
    for (int k = model.actuatedOffset(); k < model.nv; ++k)
      if (std::isfinite(limit[k])) {
        rows_.push_back(Row{k, limit[k]});
        joints_.push_back(jointOfVelocity(model, k));
      }
  }

  const char* type() const override { return "joint-velocity-limits"; }

  void setup(const VariableLayout& layout) override {
    resize(0, static_cast<int>(rows_.size()), layout.size());
    for (std::size_t i = 0; i < rows_.size(); ++i) A_in_(static_cast<int>(i), layout.qddOffset() + rows_[i].v) = 1.0;
  }

  void update(const ControlContext& ctx) override {
    const double dt = ctx.dt;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const Row& r = rows_[i];
      const double v = ctx.state.v[r.v];
      // Above the limit (pushed), ask for no more deceleration than the
      // joint has: the rows stay feasible and the speed comes back.
      const double braking = braking_[r.v];
      lower_[static_cast<int>(i)] = std::min((-r.limit - v) / dt, braking);
      upper_[static_cast<int>(i)] = std::max((r.limit - v) / dt, -braking);
    }
  }

  void describeInequality(int row, char* text, std::size_t size) const override {
    describeJointRow(*this, joints_, row, text, size);
  }

 private:
  struct Row {
    int v;
    double limit;
  };
  static constexpr double kDefaultBraking = 10.0;  ///< rad/s^2 (m/s^2): docs/constraints.md
  std::vector<Row> rows_;
  std::vector<std::string> joints_;
  VectorX braking_;
};

}  // namespace

std::unique_ptr<Constraint> makeJointVelocityLimits(const ConstraintSetup& setup) {
  return std::make_unique<JointVelocityLimits>(setup);
}

}  // namespace hierarch::constraints
