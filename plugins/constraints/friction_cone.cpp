// friction-cone: the Coulomb cone |f_t| <= mu f_z of a contact force (local z
// is the contact normal), linearised as the pyramid with N facets inscribed
// in it (GHC appendix B §3.3 "linearized Coulomb friction cones"; the iCub
// torque-minimisation report, eq. 5.13). The pyramid's edges lie on the cone
// at the angles (2k + 1) pi / N, so facet k has the outward normal at
// phi_k = 2 pi k / N and the row
//   cos(phi_k) f_x + sin(phi_k) f_y - mu cos(pi / N) f_z <= 0,   k = 0 .. N-1.
// With `min_normal_force` one more row: f_z >= f_min.
// `normal: +z | -z` (default +z): the local axis along which the environment
// pushes on the robot (-z for a tool frame whose z points out of the robot,
// e.g. lwr_ee pressing on a surface).
// (f_z above is then -f_z.)
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "constraint_config_reading.hpp"
#include "constraint_factories.hpp"

namespace hierarch::constraints {
namespace {

class FrictionCone final : public Constraint {
 public:
  /// More facets than this buy nothing (64 facets: the pyramid is within 0.12 %
  /// of the cone) and cost a row each in every QP (docs/constraints.md).
  static constexpr int kMaxFacets = 64;

  explicit FrictionCone(const ConstraintSetup& setup) : Constraint(setup), config_(namedConfig(setup)) {
    contact_ = config_.get<std::string>("contact");
    mu_ = config_.get<double>("mu");
    if (!(mu_ >= 0.0) || !std::isfinite(mu_)) config_.failAt("mu", "must be a non-negative number");
    facets_ = config_.boundedInt("facets", 4, 3, kMaxFacets);
    sign_ = readNormalSign(config_);
    has_min_ = config_.has("min_normal_force");
    if (has_min_) {
      min_normal_force_ = config_.get<double>("min_normal_force");
      if (!std::isfinite(min_normal_force_)) config_.failAt("min_normal_force", "must be finite");
    }
  }

  const char* type() const override { return "friction-cone"; }

  void setup(const VariableLayout& layout) override {
    const ContactVariable& c = findContact(layout, config_, "contact", contact_);
    resize(0, facets_ + (has_min_ ? 1 : 0), layout.size());
    const double pi = std::acos(-1.0);
    const double inscribed = mu_ * std::cos(pi / facets_);
    for (int k = 0; k < facets_; ++k) {
      const double phi = 2.0 * pi * k / facets_;
      A_in_(k, c.offset + 0) = std::cos(phi);
      A_in_(k, c.offset + 1) = std::sin(phi);
      A_in_(k, c.offset + 2) = -inscribed * sign_;
      upper_[k] = 0.0;
    }
    if (has_min_) {
      A_in_(facets_, c.offset + 2) = sign_;
      lower_[facets_] = min_normal_force_;
    }
  }

  void update(const ControlContext&) override {}  // constant rows

  void describeInequality(int row, char* text, std::size_t size) const override {
    if (row == facets_)
      std::snprintf(text, size, "contact '%s' minimum normal force", contact_.c_str());
    else
      std::snprintf(text, size, "contact '%s' facet %d", contact_.c_str(), row);
  }

 private:
  ConfigNode config_;
  std::string contact_;
  double mu_ = 0.0;
  int facets_ = 4;
  bool has_min_ = false;
  double min_normal_force_ = 0.0;
  double sign_ = 1.0;
};

}  // namespace

std::unique_ptr<Constraint> makeFrictionCone(const ConstraintSetup& setup) {
  return std::make_unique<FrictionCone>(setup);
}

}  // namespace hierarch::constraints
