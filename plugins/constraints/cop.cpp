// cop: the centre of pressure of a planar contact stays in the rectangle
// [x_min, x_max] x [y_min, y_max] of the contact frame. With the wrench
// [f; m] at the frame origin in local axes (z the contact normal), the CoP is
// (-m_y / f_z, m_x / f_z) (iCub paper, appendix B.1, eq. 25); for f_z > 0 the
// bounds are linear:
//   x_min f_z <= -m_y <= x_max f_z,   y_min f_z <= m_x <= y_max f_z,
// four rows, each "<= 0":
//   -m_y - x_max f_z,  m_y + x_min f_z,  m_x - y_max f_z,  -m_x + y_min f_z.
// (Together they imply f_z >= 0.)
#include <cstdio>
#include <memory>
#include <string>

#include "constraint_config_reading.hpp"
#include "constraint_factories.hpp"

namespace hierarch::constraints {
namespace {

class Cop final : public Constraint {
 public:
  explicit Cop(const ConstraintSetup& setup) : Constraint(setup), config_(namedConfig(setup)) {
    contact_ = config_.get<std::string>("contact");
    x_ = config_.vector("x", 2);
    y_ = config_.vector("y", 2);
    if (!x_.allFinite() || !(x_[0] < x_[1])) config_.failAt("x", "expected [min, max] with min < max");
    if (!y_.allFinite() || !(y_[0] < y_[1])) config_.failAt("y", "expected [min, max] with min < max");
  }

  const char* type() const override { return "cop"; }

  void setup(const VariableLayout& layout) override {
    const ContactVariable& c = findContact(layout, config_, "contact", contact_);
    if (c.dimension != 6)
      config_.failAt("contact", "contact '" + contact_ + "' is a point contact (3 force components): a CoP needs a "
                                "planar contact (contact_type: planar)");
    resize(0, 4, layout.size());
    const int fz = c.offset + 2, mx = c.offset + 3, my = c.offset + 4;
    A_in_(0, my) = -1.0;  // -m_y - x_max f_z <= 0
    A_in_(0, fz) = -x_[1];
    A_in_(1, my) = 1.0;  // m_y + x_min f_z <= 0
    A_in_(1, fz) = x_[0];
    A_in_(2, mx) = 1.0;  // m_x - y_max f_z <= 0
    A_in_(2, fz) = -y_[1];
    A_in_(3, mx) = -1.0;  // -m_x + y_min f_z <= 0
    A_in_(3, fz) = y_[0];
    upper_.setZero();
  }

  void update(const ControlContext&) override {}  // constant rows

  void describeInequality(int row, char* text, std::size_t size) const override {
    static const char* const edges[] = {"front (x max)", "back (x min)", "left (y max)", "right (y min)"};
    std::snprintf(text, size, "contact '%s' CoP %s edge", contact_.c_str(), row >= 0 && row < 4 ? edges[row] : "?");
  }

 private:
  ConfigNode config_;
  std::string contact_;
  VectorX x_, y_;
};

}  // namespace

std::unique_ptr<Constraint> makeCop(const ConstraintSetup& setup) { return std::make_unique<Cop>(setup); }

}  // namespace hierarch::constraints
