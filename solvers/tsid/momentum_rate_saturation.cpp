#include "momentum_rate_saturation.hpp"

#include <utility>

namespace hierarch::solvers {

MomentumRateSaturation::MomentumRateSaturation(std::unique_ptr<QpBackend> qp, double angular_weight)
    : qp_(std::move(qp)) {
  s_ << 1.0, 1.0, 1.0, angular_weight, angular_weight, angular_weight;
}

void MomentumRateSaturation::configure(int nf, int n_in) {
  SA_ = MatrixX::Zero(6, nf);
  problem_.resize(nf, 0, n_in);
  qp_->reserve(nf, 0, n_in);
  result_.x = VectorX::Zero(nf);
  shortfall_ = 0.0;
}

bool MomentumRateSaturation::solve(const MatrixX& A, const Vector6& r, const MatrixX& D, const VectorX& l,
                                   const VectorX& u, VectorX& f) {
  // 1/2 |S A f - S r|^2 + 1/2 eps |f - f_p|^2: H = (SA)^T SA + eps I, g = -(SA)^T S r - eps f_p.
  SA_.noalias() = s_.asDiagonal() * A;
  Sr_ = s_.cwiseProduct(r);
  problem_.H.noalias() = SA_.transpose() * SA_;
  problem_.H.diagonal().array() += kEps;
  problem_.g.noalias() = -SA_.transpose() * Sr_;
  problem_.g -= kEps * f;
  problem_.A = D;
  problem_.l = l;
  problem_.u = u;
  if (qp_->solve(problem_, result_) != QpStatus::Optimal) return false;
  f = result_.x;
  residual_.noalias() = SA_ * f;
  residual_ -= Sr_;
  shortfall_ = residual_.norm();
  return true;
}

}  // namespace hierarch::solvers
