#pragma once
// Where an HQP level's damped directions are pulled (issue 14 part 3).
//
// The singularity-robust damping (singular_value_filter.hpp) adds
// lambda_i^2 (v_i^T z - c_i)^2 to a level's objective for each direction v_i
// it sees weakly (singular value s_i < eps). With c_i = 0 (the default) the
// damped direction keeps the acceleration the higher levels left, so it has
// no velocity feedback of its own: near an algorithmic singularity (K3's
// wrist, joint 6 at 0 with the elbow's target out of reach) the arm swings
// through the singular configuration at the joint-velocity bound. Two
// references, both continuous in s_i:
//  * velocity damping, kv > 0: the increment along u_i = Z v_i that best
//    gives qdd = -kv v on the acceleration rows. It depends on the state only,
//    so lower tasks still never change a higher level's residual (strict);
//  * hand-over, ratio h > 1: as s_i falls from h x the rank threshold to the
//    threshold, c_i moves (a cosine in log s_i) to what the first lower level
//    that sees u_i asks along it (or to the least-norm level's wish when none
//    does). Below the threshold the direction becomes that level's anyway
//    (row_space_elimination.hpp); without the hand-over the command jumps
//    when it does (a kick every 0.3 s on K3 once the arm sits at the
//    singularity). Lower tasks then move a higher level's residual, by at
//    most s_i |dc| <= h x the rank threshold x |dc|: strict above that zone.
// Allocation-free after reserve().
#include <algorithm>
#include <cmath>

#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::solvers {

/// 1 at or below the rank threshold, 0 at `ratio` times it and above, a
/// cosine in log(s) in between (continuous, monotone).
inline double handOverWeight(double singular_value, double rank_threshold, double ratio) {
  if (!(ratio > 1.0) || !(rank_threshold > 0.0)) return 0.0;
  const double r = singular_value / rank_threshold;
  if (r <= 1.0) return 1.0;
  if (r >= ratio) return 0.0;
  return 0.5 * (1.0 + std::cos(M_PI * std::log(r) / std::log(ratio)));
}

/// The coordinate c along the unit x-space direction u that brings the
/// acceleration rows [qdd_offset, qdd_offset + nv) of x + c u closest to
/// -kv v (least squares); 0 when u moves no acceleration.
template <typename U, typename X, typename V>
double velocityDampingCoordinate(const U& u, const X& x, const V& v, int qdd_offset, double kv) {
  const int nv = static_cast<int>(v.size());
  const auto uq = u.segment(qdd_offset, nv);
  const double den = uq.squaredNorm();
  if (!(den > 1e-12 * u.squaredNorm())) return 0.0;
  return uq.dot(-kv * v - x.segment(qdd_offset, nv)) / den;
}

/// Sums, over the rows A (scaled by sqrt(w)) of one level, the 1-D least
/// squares of min_c |A (x + c u) - b|^2: c = -sum (A u).(A x - b) / sum |A u|^2.
class LowerLevelPull {
 public:
  void reserve(int max_rows) {
    Au_ = VectorX::Zero(std::max(max_rows, 1));
    r_ = VectorX::Zero(std::max(max_rows, 1));
  }
  void clear() { num_ = den_ = scale_ = 0.0; }
  template <typename U, typename X>
  void add(const MatrixX& A, const VectorX& b, double w, const U& u, const X& x) {
    const int m = static_cast<int>(A.rows());
    auto Au = Au_.head(m);
    auto r = r_.head(m);
    Au.noalias() = A * u;
    r.noalias() = A * x;
    r -= b;
    num_ += w * Au.dot(r), den_ += w * Au.squaredNorm(), scale_ += w * A.squaredNorm();
  }
  /// Whether the rows added see u (relative to their own size).
  bool sees() const { return den_ > 1e-12 * scale_ && den_ > 0.0; }
  double coordinate() const { return -num_ / den_; }

 private:
  VectorX Au_, r_;
  double num_ = 0.0, den_ = 0.0, scale_ = 0.0;
};

}  // namespace hierarch::solvers
