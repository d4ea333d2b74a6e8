#pragma once
// The sandbox's own record of the GHC priority matrix alpha (the solver
// interface can set and schedule alphas but not read them back): initialised
// from strict levels as GHC does, and following every setPriority /
// scheduleTransition the director sends, with the same cosine profile
//   alpha(t) = a0 + (a1 - a0) (0.5 - 0.5 cos(pi (t - t1) / (t2 - t1))),
// so that the log can show alpha(t). value() does not allocate.
#include <vector>

#include "hierarch/problem/priorities.hpp"

namespace hierarch::sandbox {

class PriorityMirror {
 public:
  /// alpha_ij = 1 if task j is in a higher level than task i, else 0; alpha_ii = 0.
  void reset(int num_tasks, const Priorities& priorities);
  int numTasks() const { return n_; }
  double value(int i, int j, double t) const;
  /// The value alpha_ij settles at (the end of its last transition).
  double target(int i, int j) const { return entry(i, j).a1; }
  /// The end of the last transition of any alpha_ik or alpha_ki (k any task,
  /// i itself included); -inf when none was ever scheduled.
  double lastChange(int i) const;
  /// Records a transition of alpha_ij (and alpha_ji = 1 - alpha_ij) from its value at t1.
  void schedule(int i, int j, double alpha, double t1, double t2);
  /// The strict alphas of `levels` (task indices).
  static double strictAlpha(const std::vector<int>& level_of_task, int i, int j);

 private:
  struct Entry {
    double a0 = 0.0, a1 = 0.0, t1 = 0.0, t2 = 0.0;
    bool scheduled = false;
  };
  const Entry& entry(int i, int j) const { return entries_[i * n_ + j]; }
  Entry& entry(int i, int j) { return entries_[i * n_ + j]; }
  int n_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace hierarch::sandbox
