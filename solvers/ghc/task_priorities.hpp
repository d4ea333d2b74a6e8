#pragma once
// The task priority matrix alpha of a GHC solver, as the HierarchySolver
// interface sees it (task order of the controller): immediate values, the
// solver's own cosine transitions, and a whole matrix set from the
// Controller's run-time hierarchy. Shared by `ghc` and `ghc-quasistatic`.
// Nothing here allocates after configure().
#include <Eigen/Core>

#include "alpha_schedule.hpp"

namespace hierarch::ghc {

class TaskPriorities {
 public:
  void configure(const Eigen::MatrixXd& initial) {
    alpha_ = initial;
    schedule_.configure(static_cast<int>(initial.rows()));
  }
  int numTasks() const { return static_cast<int>(alpha_.rows()); }
  bool setNow(int i, int j, double a) { return schedule_.setNow(i, j, a, alpha_); }
  bool transition(int i, int j, double a, double t1, double t2) { return schedule_.transition(i, j, a, t1, t2, alpha_); }
  /// The whole matrix (entries in [0, 1], the right size), transitions cancelled.
  bool setAll(const Eigen::MatrixXd& alpha) {
    if (alpha.rows() != alpha_.rows() || alpha.cols() != alpha_.cols()) return false;
    if (!((alpha.array() >= 0.0).all() && (alpha.array() <= 1.0).all())) return false;
    alpha_ = alpha;
    schedule_.cancelAll();
    return true;
  }
  /// Evaluates the solver's own transitions at t.
  void advance(double t) { schedule_.apply(t, alpha_); }
  double value(int i, int j) const { return alpha_(i, j); }
  const Eigen::MatrixXd& matrix() const { return alpha_; }

 private:
  Eigen::MatrixXd alpha_;
  AlphaSchedule schedule_;
};

}  // namespace hierarch::ghc
