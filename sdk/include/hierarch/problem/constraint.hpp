#pragma once
// A constraint writes hard rows over the decision vector: equalities
// A_eq x = b_eq and inequalities l <= A_in x <= u. Every hierarchy solver
// enforces them at every level.
#include <cstddef>
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/control_context.hpp"

namespace hierarch {

struct ConstraintSetup {
  const Model& model;
  ConfigNode config;  ///< The constraint's own YAML node; report unknown keys.
  std::string name;
  double dt = 0.001;
};

class Constraint {
 public:
  explicit Constraint(const ConstraintSetup& setup) : name_(setup.name) {}
  virtual ~Constraint() = default;
  Constraint(const Constraint&) = delete;
  Constraint& operator=(const Constraint&) = delete;

  const std::string& name() const { return name_; }
  virtual const char* type() const = 0;

  /// Contacts whose wrenches this constraint introduces as variables.
  virtual std::vector<ContactDeclaration> declaredContacts() const { return {}; }

  /// Called once the layout is final (and again if it changes): size the rows
  /// with resize(); may throw ConfigError (e.g. an unknown contact name).
  virtual void setup(const VariableLayout& layout) = 0;

  /// Fills the rows for this control instant. Must not allocate.
  virtual void update(const ControlContext& ctx) = 0;

  /// Run-time switch, for constraints that support it (`contact`): a
  /// disabled constraint keeps its row counts (no reconfiguration, no
  /// allocation) but writes other rows (a disabled contact pins its wrench
  /// to zero). Returns false, and changes nothing, when the constraint
  /// cannot be switched (the default).
  virtual bool setEnabled(bool enabled) {
    (void)enabled;
    return false;
  }
  /// Whether the constraint is enabled (always true for one that cannot be switched).
  virtual bool enabled() const { return true; }

  /// What inequality row `row` bounds, for messages ("joint 'knee'",
  /// "contact 'l_foot' facet 3"): at most `size` characters, written with no
  /// allocation (it runs inside the control step when a step fails). The
  /// default writes "row <row>".
  virtual void describeInequality(int row, char* text, std::size_t size) const;

  /// Whether an infeasible step may relax these rows before the others
  /// (ElasticRelaxation tries with the others held first). Actuator limits,
  /// which a real robot cannot exceed, say no (torque-limits). Default: yes.
  virtual bool relaxableFirst() const { return true; }

  /// Widens inequality row `row` to [lower - by, upper + by] (by >= 0) until
  /// the next update(): the Controller's `relax` fallback (docs/config.md)
  /// uses it to re-solve a step that was infeasible. Allocation-free.
  void relaxInequality(int row, double by) {
    lower_[row] -= by;
    upper_[row] += by;
  }

  int numEqualities() const { return static_cast<int>(b_eq_.size()); }
  int numInequalities() const { return static_cast<int>(lower_.size()); }
  const MatrixX& equalityMatrix() const { return A_eq_; }
  const VectorX& equalityVector() const { return b_eq_; }
  const MatrixX& inequalityMatrix() const { return A_in_; }
  const VectorX& lowerBound() const { return lower_; }
  const VectorX& upperBound() const { return upper_; }

 protected:
  /// Sizes the rows (zeros; bounds at -inf/+inf).
  void resize(int num_equalities, int num_inequalities, int num_variables);
  MatrixX A_eq_;
  VectorX b_eq_;
  MatrixX A_in_;
  VectorX lower_, upper_;

 private:
  std::string name_;
};

}  // namespace hierarch
