// unilateral: a contact pushes, never pulls: f_z >= f_min (local z the
// contact normal; iCub paper §2.2, planar unilateral contacts). One row.
// `normal: +z | -z` (default +z): the local axis along which the environment
// pushes on the robot (-z for a tool frame whose z points out of the robot,
// e.g. lwr_ee pressing on a surface).
#include <cstdio>
#include <memory>
#include <string>

#include "constraint_config_reading.hpp"
#include "constraint_factories.hpp"

namespace hierarch::constraints {
namespace {

class Unilateral final : public Constraint {
 public:
  explicit Unilateral(const ConstraintSetup& setup) : Constraint(setup), config_(namedConfig(setup)) {
    contact_ = config_.get<std::string>("contact");
    min_normal_force_ = config_.get<double>("min_normal_force", 0.0);
    if (!std::isfinite(min_normal_force_)) config_.failAt("min_normal_force", "must be finite");
    sign_ = readNormalSign(config_);
  }

  const char* type() const override { return "unilateral"; }

  void setup(const VariableLayout& layout) override {
    const ContactVariable& c = findContact(layout, config_, "contact", contact_);
    resize(0, 1, layout.size());
    A_in_(0, c.offset + 2) = sign_;
    lower_[0] = min_normal_force_;
  }

  void update(const ControlContext&) override {}  // constant rows

  void describeInequality(int, char* text, std::size_t size) const override {
    std::snprintf(text, size, "contact '%s' normal force", contact_.c_str());
  }

 private:
  ConfigNode config_;
  std::string contact_;
  double min_normal_force_ = 0.0;
  double sign_ = 1.0;
};

}  // namespace

std::unique_ptr<Constraint> makeUnilateral(const ConstraintSetup& setup) {
  return std::make_unique<Unilateral>(setup);
}

}  // namespace hierarch::constraints
