#include "hierarch/problem/priority_schedule.hpp"

#include <algorithm>
#include <limits>

namespace hierarch {

Eigen::MatrixXd PrioritySchedule::strictAlphas(const Priorities& priorities, const std::vector<char>& deleted, int nt) {
  Eigen::MatrixXd alpha = Eigen::MatrixXd::Zero(nt, nt);
  std::vector<int> level(static_cast<std::size_t>(nt));
  for (int k = 0; k < nt; ++k) {
    const int l = priorities.levelOf(k);
    level[k] = l < 0 ? 1 << 20 : l;  // a task in no level is the lowest
  }
  auto gone = [&](int k) { return k < static_cast<int>(deleted.size()) && deleted[k] != 0; };
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nt; ++j) {
      if (i == j) alpha(i, j) = gone(i) ? 1.0 : 0.0;
      else if (gone(j) && !gone(i)) alpha(i, j) = 0.0;
      else if (gone(i) && !gone(j)) alpha(i, j) = 1.0;
      else alpha(i, j) = level[j] < level[i] ? 1.0 : 0.0;
    }
  return alpha;
}

void PrioritySchedule::reset(const Eigen::MatrixXd& alpha) {
  value_ = alpha;
  const int n = static_cast<int>(alpha.rows());
  ramps_.assign(static_cast<std::size_t>(n * n), ScalarRamp{});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) entry(i, j).from = entry(i, j).to = alpha(i, j);
  last_change_.assign(static_cast<std::size_t>(n), -std::numeric_limits<double>::infinity());
}

void PrioritySchedule::remap(const std::vector<int>& new_index_of_old, const Eigen::MatrixXd& fill) {
  const Eigen::MatrixXd old_value = value_;
  const std::vector<ScalarRamp> old_ramps = ramps_;
  const std::vector<double> old_last = last_change_;
  const int n_old = static_cast<int>(old_value.rows());
  reset(fill);
  const int n = numTasks();
  for (int a = 0; a < n_old; ++a) {
    const int i = new_index_of_old[a];
    if (i < 0) continue;
    last_change_[i] = old_last[a];
    for (int b = 0; b < n_old; ++b) {
      const int j = new_index_of_old[b];
      if (j < 0) continue;
      value_(i, j) = old_value(a, b);
      entry(i, j) = old_ramps[static_cast<std::size_t>(a * n_old + b)];
    }
  }
  (void)n;
}

void PrioritySchedule::moveEntry(int i, int j, double a, double t1, double t2) {
  ScalarRamp& r = entry(i, j);
  r.from = value_(i, j);
  r.to = a;
  r.t1 = t1;
  r.t2 = std::max(t1, t2);
  r.active = true;
  last_change_[i] = std::max(last_change_[i], r.t2);
  last_change_[j] = std::max(last_change_[j], r.t2);
}

void PrioritySchedule::moveTo(const Eigen::MatrixXd& target, double t1, double t2) {
  const int n = numTasks();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (target(i, j) != entry(i, j).to) moveEntry(i, j, target(i, j), t1, t2);
}

void PrioritySchedule::moveTask(int i, const Eigen::MatrixXd& target, double t1, double t2) {
  for (int k = 0; k < numTasks(); ++k) {
    if (target(i, k) != entry(i, k).to) moveEntry(i, k, target(i, k), t1, t2);
    if (k != i && target(k, i) != entry(k, i).to) moveEntry(k, i, target(k, i), t1, t2);
  }
}

bool PrioritySchedule::advance(double t) {
  bool changed = false;
  const int n = numTasks();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      ScalarRamp& r = entry(i, j);
      if (!r.active) continue;
      const double a = r.at(t);
      if (a != value_(i, j)) value_(i, j) = a, changed = true;
      if (r.done(t)) r.active = false;
    }
  return changed;
}

double PrioritySchedule::lastChange(int i) const { return last_change_[static_cast<std::size_t>(i)]; }

}  // namespace hierarch
