#pragma once
// The priority matrix alpha of GHC in the Controller (docs/config.md, "Run-time
// hierarchy"): alpha_ij in [0, 1] is the priority of task j with respect to
// task i (0: j strictly lower or in the same level, 1: j strictly higher),
// alpha_ii task i's existence (0: active, 1: deleted). Each entry moves on its
// own cosine ramp towards a target, so a hierarchy change is one target
// matrix; a swap keeps alpha_ji = 1 - alpha_ij at every instant because both
// entries share the window. Tasks of one level keep alpha_ij = alpha_ji = 0:
// the solvers read that pattern as "one level" (ghc: one shared variable).
// advance() does not allocate.
#include <Eigen/Core>
#include <vector>

#include "hierarch/problem/cosine_ramp.hpp"
#include "hierarch/problem/priorities.hpp"

namespace hierarch {

class PrioritySchedule {
 public:
  /// The strict alphas of `priorities` for nt tasks, `deleted` ones taken
  /// out: nobody is projected into a deleted task (alpha_kd = 0, alpha_dk = 1).
  static Eigen::MatrixXd strictAlphas(const Priorities& priorities, const std::vector<char>& deleted, int nt);

  /// Every entry at `alpha`, no ramp.
  void reset(const Eigen::MatrixXd& alpha);
  int numTasks() const { return static_cast<int>(value_.rows()); }
  /// Keeps the entries of the tasks kept (old index -> new index, -1: removed);
  /// new tasks' rows and columns from `fill`.
  void remap(const std::vector<int>& new_index_of_old, const Eigen::MatrixXd& fill);

  /// Moves every entry to `target` over [t1, t2] (entries already heading there are left alone).
  void moveTo(const Eigen::MatrixXd& target, double t1, double t2);
  /// Moves the entries of task i (its row, its column) to `target`'s: an
  /// insertion or deletion leaves the other pairs as they are.
  void moveTask(int i, const Eigen::MatrixXd& target, double t1, double t2);
  /// Moves one entry to `a` over [t1, t2] (a step at t1 when t2 <= t1).
  void moveEntry(int i, int j, double a, double t1, double t2);
  /// Evaluates every ramp at t; true when some value changed.
  bool advance(double t);

  double value(int i, int j) const { return value_(i, j); }
  double target(int i, int j) const { return entry(i, j).to; }
  const Eigen::MatrixXd& values() const { return value_; }
  /// The end of the last change of any alpha_ik or alpha_ki (-inf when none).
  double lastChange(int i) const;

 private:
  ScalarRamp& entry(int i, int j) { return ramps_[static_cast<std::size_t>(i * numTasks() + j)]; }
  const ScalarRamp& entry(int i, int j) const { return ramps_[static_cast<std::size_t>(i * numTasks() + j)]; }

  Eigen::MatrixXd value_;
  std::vector<ScalarRamp> ramps_;
  std::vector<double> last_change_;
};

}  // namespace hierarch
