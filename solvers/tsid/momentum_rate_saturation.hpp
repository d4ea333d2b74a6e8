#pragma once
// The closest realisable momentum rate under the contact bounds (tsid's
// `saturation`, min-torque force distribution). When the CoM task's PD and
// the angular-momentum damping ask for a total wrench that the friction
// pyramids, CoP rectangles and minimum normal forces cannot give (a push: the
// CoP the CoM acceleration needs lies beyond the soles), the exact
// distribution A f = r has no admissible f and the step would be infeasible.
// Instead the wrenches (at the contact centres, local axes) are
//
//   f = argmin 1/2 |S (A f - r)|^2 + 1/2 eps |f - f_p|^2   s.t.  l <= D f <= u,
//
// S = diag(1, 1, 1, s_a, s_a, s_a): the linear momentum rate (the CoM) is kept
// first and the angular one gives way first (s_a < 1: the upper body rotates,
// the hip strategy). f_p is the exact least-W-norm distribution: when it is
// admissible the minimum is f = f_p (both terms zero), so nothing changes while
// the bounds are not reached. eps = 1e-8 only makes the QP strictly convex in
// null(A). solve() does not allocate after configure() (backend reserved).
#include <memory>

#include "hierarch/qp/qp_backend.hpp"
#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::solvers {

class MomentumRateSaturation {
 public:
  /// angular_weight = s_a > 0; qp: the backend of the saturation QP.
  MomentumRateSaturation(std::unique_ptr<QpBackend> qp, double angular_weight);

  /// Sizes the QP: nf wrench variables, n_in inequality rows (may allocate).
  void configure(int nf, int n_in);

  /// A (6 x nf), r (6), D (n_in x nf) with bounds l, u; f holds f_p on entry
  /// and the saturated wrenches on return. False when the QP fails (f unchanged).
  bool solve(const MatrixX& A, const Vector6& r, const MatrixX& D, const VectorX& l, const VectorX& u, VectorX& f);

  /// |S (A f - r)| of the last solve: 0 when nothing was saturated.
  double lastShortfall() const { return shortfall_; }

 private:
  static constexpr double kEps = 1e-8;
  std::unique_ptr<QpBackend> qp_;
  QpProblem problem_;
  QpResult result_;
  Vector6 s_ = Vector6::Ones();
  MatrixX SA_;
  Vector6 Sr_ = Vector6::Zero(), residual_ = Vector6::Zero();
  double shortfall_ = 0.0;
};

}  // namespace hierarch::solvers
