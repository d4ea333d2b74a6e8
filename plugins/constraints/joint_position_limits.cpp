// joint-position-limits: one acceleration bound per joint with finite URDF
// limits (continuous joints and the free flyer get none), in one of two
// formulations:
//  - `viable` (the default): position, velocity and braking made jointly
//    viable in discrete time (viable_joint_bounds.hpp, after Del Prete 2018):
//    the joint never arrives near a limit faster than `braking_acceleration`
//    can stop it, and the bounds never ask for more than that deceleration;
//  - `one-period`: the bound of GHC §III.B (the approximation above eq. 9),
//    q + v dt + 1/2 qdd dt^2 inside [lower + margin, upper - margin], which
//    turns infeasible when a joint reaches its limit at speed.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "constraint_config_reading.hpp"
#include "constraint_factories.hpp"
#include "viable_joint_bounds.hpp"

namespace hierarch::constraints {
namespace {

enum class Formulation { Viable, OnePeriod };

Formulation readFormulation(const ConfigNode& config) {
  const std::string name = config.get<std::string>("formulation", "viable");
  if (name == "viable") return Formulation::Viable;
  if (name == "one-period") return Formulation::OnePeriod;
  config.failAt("formulation", "expected 'viable' or 'one-period', got '" + name + "'" +
                                   closestNameSuffix(name, {"viable", "one-period"}));
  return Formulation::Viable;
}

class JointPositionLimits final : public Constraint {
 public:
  explicit JointPositionLimits(const ConstraintSetup& setup) : Constraint(setup) {
    const ConfigNode config = namedConfig(setup);
    const double margin = config.get<double>("margin", 0.0);
    if (!(margin >= 0.0) || !std::isfinite(margin)) config.failAt("margin", "must be a non-negative number of rad (or m)");
    formulation_ = readFormulation(config);
    const Model& model = setup.model;
    const VectorX velocity = readJointLimits(model, config, "velocity_limit", model.velocity_limit);
    const VectorX braking =
        readJointLimits(model, config, "braking_acceleration", VectorX::Constant(model.nv, kDefaultBraking));
    for (const Body& body : model.bodies) {
      if (body.nv != 1 || body.nq != 1) continue;  // the root and the free flyer
      const double lo = model.lower_position[body.idx_q];
      const double hi = model.upper_position[body.idx_q];
      if (!std::isfinite(lo) || !std::isfinite(hi)) continue;  // continuous joint
      if (!(hi - lo > 2.0 * margin))
        config.failAt("margin", "leaves no room for joint '" + body.joint_name + "' (range " + std::to_string(hi - lo) +
                                    ")");
      const double vmax = velocity[body.idx_v] > 0.0 ? velocity[body.idx_v] : kInfinity;  // URDF 0: none
      rows_.push_back(Row{body.idx_q, body.idx_v, {lo + margin, hi - margin, vmax, braking[body.idx_v]}});
      joint_names_.push_back(body.joint_name);
    }
  }

  const char* type() const override { return "joint-position-limits"; }

  void setup(const VariableLayout& layout) override {
    resize(0, static_cast<int>(rows_.size()), layout.size());
    for (std::size_t i = 0; i < rows_.size(); ++i) A_in_(static_cast<int>(i), layout.qddOffset() + rows_[i].v) = 1.0;
  }

  void update(const ControlContext& ctx) override {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const Row& r = rows_[i];
      const double q = ctx.state.q[r.q], v = ctx.state.v[r.v];
      const AccelerationBounds b = formulation_ == Formulation::Viable
                                       ? viableBounds(q, v, ctx.dt, r.limits)
                                       : onePeriodBounds(q, v, ctx.dt, r.limits.lower, r.limits.upper);
      lower_[static_cast<int>(i)] = b.lower;
      upper_[static_cast<int>(i)] = b.upper;
    }
  }

  void describeInequality(int row, char* text, std::size_t size) const override {
    describeJointRow(*this, joint_names_, row, text, size);
  }

 private:
  static constexpr double kDefaultBraking = 10.0;  ///< rad/s^2 (m/s^2): docs/constraints.md
  struct Row {
    int q, v;  ///< Coordinates in q and in v.
    JointBoundLimits limits;
  };
  Formulation formulation_ = Formulation::Viable;
  std::vector<Row> rows_;
  std::vector<std::string> joint_names_;
};

}  // namespace

std::unique_ptr<Constraint> makeJointPositionLimits(const ConstraintSetup& setup) {
  return std::make_unique<JointPositionLimits>(setup);
}

}  // namespace hierarch::constraints
