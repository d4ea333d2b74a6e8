#pragma once
// The smallest widening of the hard inequalities that makes a control step
// feasible, and the row that needs it most: how the Controller names the
// cause of an infeasible step and relaxes it (docs/config.md, "Command and
// failure").
//
// Over the decision vector x of the layout and one slack s_i >= 0 per
// inequality row i of every constraint (row scaled by nu_i = max(1, |a_i|)):
//   minimise   1/2 |s|^2 + 1/2 eps |x|^2
//   subject to A_eq x = b_eq                        (every constraint's equalities, kept hard)
//              l_i - nu_i s_i <= a_i x <= u_i + nu_i s_i
// (a phase-1 "elastic" programme in the least-squares sense), first with the
// slacks of the constraints that must not give (Constraint::relaxableFirst:
// actuator limits) held at 0, then, when that is infeasible too, with every
// slack free. Tasks play no part: feasibility depends on the hard rows only. Solved by the built-in
// active-set backend; allocation-free after configure().
#include <vector>

#include "hierarch/problem/constraint.hpp"
#include "hierarch/qp/active_set_qp.hpp"

namespace hierarch {

class ElasticRelaxation {
 public:
  /// The row that needs the largest (scaled) widening.
  struct Culprit {
    int constraint = -1;  ///< Index in the constraint list; -1: none found.
    int row = -1;         ///< Inequality row of that constraint.
    bool lower = true;    ///< The lower side (l <= a x) is the one short.
    double by = 0.0;      ///< How far a x lies outside [l, u] at the relaxed solution.
  };

  /// Sizes everything for these constraints over `num_variables` (may allocate).
  void configure(const std::vector<Constraint*>& constraints, int num_variables);

  /// Solves the elastic programme for the rows the constraints hold now.
  /// False when even the equalities contradict each other (message() says
  /// which row), or the backend failed.
  bool solve(const std::vector<Constraint*>& constraints);

  /// Widening of inequality row `row` of constraint `c` (>= 0), from the last solve().
  double widening(int c, int row) const { return widening_[static_cast<std::size_t>(offsets_[c] + row)]; }
  const Culprit& culprit() const { return culprit_; }
  /// The backend's message when solve() returned false.
  const std::string& message() const { return result_.message; }
  int iterations() const { return result_.iterations; }

 private:
  void fill(const std::vector<Constraint*>& constraints);

  int n_ = 0, m_ = 0, n_eq_ = 0;
  std::vector<int> offsets_;  ///< First stacked inequality row of each constraint.
  std::vector<double> scale_, widening_;
  QpProblem problem_;
  QpResult result_;
  ActiveSetQp qp_;
  Culprit culprit_;
};

}  // namespace hierarch
