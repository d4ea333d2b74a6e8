#pragma once
// Run-time changes of GHC's priority matrix: immediate values and cosine
// transitions over [t1, t2] (the paper's eq. 20).
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace hierarch::ghc {

/// Run-time alpha changes: immediate values and cosine transitions (GHC eq. 20
/// generalised to any start and end value). Allocation-free after configure.
class AlphaSchedule {
 public:
  void configure(int nt) {
    nt_ = nt;
    active_.assign(nt * nt, 0);
    a0_.assign(nt * nt, 0.0), a1_.assign(nt * nt, 0.0), t1_.assign(nt * nt, 0.0), t2_.assign(nt * nt, 0.0);
  }
  bool valid(int i, int j, double a) const { return i >= 0 && j >= 0 && i < nt_ && j < nt_ && a >= 0.0 && a <= 1.0; }
  void cancel(int i, int j) {
    active_[i * nt_ + j] = 0;
    active_[j * nt_ + i] = 0;
  }
  void schedule(int i, int j, double a0, double a1, double t1, double t2) {
    cancel(i, j);
    const int k = i * nt_ + j;
    active_[k] = 1, a0_[k] = a0, a1_[k] = a1, t1_[k] = t1, t2_[k] = t2;
  }
  /// HierarchySolver::setPriority: alpha_ij = a now (alpha_ji = 1 - a), any
  /// transition of the pair cancelled. False (nothing changed) on a bad argument.
  bool setNow(int i, int j, double a, Eigen::MatrixXd& alpha) {
    if (!valid(i, j, a)) return false;
    cancel(i, j);
    alpha(i, j) = a;
    if (i != j) alpha(j, i) = 1.0 - a;
    return true;
  }
  /// Cancels every transition (the whole matrix was set from outside).
  void cancelAll() { std::fill(active_.begin(), active_.end(), 0); }
  /// HierarchySolver::scheduleTransition: from the current alpha_ij to a1
  /// over [t1, t2]. False (nothing changed) on a bad argument.
  bool transition(int i, int j, double a1, double t1, double t2, const Eigen::MatrixXd& alpha) {
    if (!valid(i, j, a1) || !(t2 > t1)) return false;
    schedule(i, j, alpha(i, j), a1, t1, t2);
    return true;
  }
  /// Writes the scheduled alphas at time t into the task alpha matrix.
  void apply(double t, Eigen::MatrixXd& alpha) {
    for (int i = 0; i < nt_; ++i)
      for (int j = 0; j < nt_; ++j) {
        const int k = i * nt_ + j;
        if (!active_[k]) continue;
        double s = (t - t1_[k]) / (t2_[k] - t1_[k]);
        s = std::min(1.0, std::max(0.0, s));
        const double a = a0_[k] + (a1_[k] - a0_[k]) * (0.5 - 0.5 * std::cos(M_PI * s));
        alpha(i, j) = a;
        if (i != j) alpha(j, i) = 1.0 - a;
        if (t >= t2_[k]) active_[k] = 0;
      }
  }

 private:
  int nt_ = 0;
  std::vector<char> active_;
  std::vector<double> a0_, a1_, t1_, t2_;
};

}  // namespace hierarch::ghc
