#include "hierarch/sandbox/priority_mirror.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hierarch::sandbox {

double PriorityMirror::strictAlpha(const std::vector<int>& level_of_task, int i, int j) {
  if (i == j) return 0.0;
  const int li = level_of_task[i], lj = level_of_task[j];
  return (lj >= 0 && li >= 0 && lj < li) ? 1.0 : 0.0;
}

void PriorityMirror::reset(int num_tasks, const Priorities& priorities) {
  n_ = num_tasks;
  entries_.assign(static_cast<std::size_t>(n_ * n_), Entry{});
  std::vector<int> level(n_, -1);
  for (int i = 0; i < n_; ++i) level[i] = priorities.levelOf(i);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) {
      Entry& e = entry(i, j);
      e.a0 = e.a1 = strictAlpha(level, i, j);
    }
}

double PriorityMirror::value(int i, int j, double t) const {
  const Entry& e = entry(i, j);
  if (t <= e.t1) return e.a0;
  if (t >= e.t2) return e.a1;
  return e.a0 + (e.a1 - e.a0) * (0.5 - 0.5 * std::cos(M_PI * (t - e.t1) / (e.t2 - e.t1)));
}

double PriorityMirror::lastChange(int i) const {
  double last = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n_; ++k) {
    if (entry(i, k).scheduled) last = std::max(last, entry(i, k).t2);
    if (entry(k, i).scheduled) last = std::max(last, entry(k, i).t2);
  }
  return last;
}

void PriorityMirror::schedule(int i, int j, double alpha, double t1, double t2) {
  const double a0 = t2 > t1 ? value(i, j, t1) : alpha;  // t2 <= t1: immediate
  entry(i, j) = Entry{a0, alpha, t1, t2, true};
  if (i != j) entry(j, i) = Entry{1.0 - a0, 1.0 - alpha, t1, t2, true};
}

}  // namespace hierarch::sandbox
