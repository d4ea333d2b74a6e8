// torque-limits: -effort <= tau <= effort on the actuated joints (GHC §III.B,
// actuation capabilities; the b_jt bounds of §V.A). effort from the URDF, or
// from `limit` (a number for every joint, a list of one per actuated joint, or
// a map joint -> limit). One row per actuated joint with a finite limit.
#include <cstdio>
#include <memory>
#include <vector>

#include "constraint_config_reading.hpp"
#include "constraint_factories.hpp"

namespace hierarch::constraints {
namespace {

class TorqueLimits final : public Constraint {
 public:
  explicit TorqueLimits(const ConstraintSetup& setup) : Constraint(setup) {
    const ConfigNode config = namedConfig(setup);
    const Model& model = setup.model;
    const VectorX limit = readJointLimits(model, config, "limit", model.effort_limit);
    for (int k = 0; k < model.numActuated(); ++k) {
      const double e = limit[model.actuatedOffset() + k];
      if (!std::isfinite(e)) continue;
      rows_.push_back(Row{k, e});
      joints_.push_back(jointOfVelocity(model, model.actuatedOffset() + k));
    }
  }

  const char* type() const override { return "torque-limits"; }

  void setup(const VariableLayout& layout) override {
    resize(0, static_cast<int>(rows_.size()), layout.size());
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const int r = static_cast<int>(i);
      A_in_(r, layout.tauOffset() + rows_[i].tau) = 1.0;
      lower_[r] = -rows_[i].limit;
      upper_[r] = rows_[i].limit;
    }
  }

  void update(const ControlContext&) override {}  // constant rows

  /// Actuators cannot exceed their limits: an infeasible step relaxes other rows first.
  bool relaxableFirst() const override { return false; }

  void describeInequality(int row, char* text, std::size_t size) const override {
    describeJointRow(*this, joints_, row, text, size);
  }

 private:
  struct Row {
    int tau;  ///< Index among the actuated joints.
    double limit;
  };
  std::vector<Row> rows_;
  std::vector<std::string> joints_;
};

}  // namespace

std::unique_ptr<Constraint> makeTorqueLimits(const ConstraintSetup& setup) {
  return std::make_unique<TorqueLimits>(setup);
}

}  // namespace hierarch::constraints
