#pragma once
// The torques read off the equality rows, shared by the solvers that
// eliminate tau before they solve (ghc, hqp): for every actuated torque the
// first row of C x = d (x = [qdd | tau | w]) in which it is the only torque
// with a non-zero coefficient, and from those rows
//   tau = t0 + T [qdd; w].
// The equation of motion's actuated rows are such rows.
#include <algorithm>
#include <vector>

#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::solvers {

class TorqueDefiningRows {
 public:
  /// Sizes for up to `rows` equality rows over nv accelerations, na torques
  /// and nw wrench coordinates. May allocate.
  void reserve(int rows, int nv, int na, int nw) {
    nv_ = nv, na_ = na, nw_ = nw;
    T_ = MatrixX::Zero(na, nv + nw);
    t0_ = VectorX::Zero(na);
    row_.assign(na, -1);
    defines_.assign(rows, 0);
  }

  /// Finds the rows and fills T and t0 from C's first C.rows() rows and d.
  /// False when some torque has no row defining it alone, when C has more
  /// rows than reserved, or when T is not finite. Allocation-free.
  bool find(const Eigen::Ref<const MatrixX>& C, const Eigen::Ref<const VectorX>& d) {
    const int rows = static_cast<int>(C.rows());
    if (rows > static_cast<int>(defines_.size()) || rows < na_) return false;
    std::fill(row_.begin(), row_.end(), -1);
    std::fill(defines_.begin(), defines_.end(), 0);
    int found = 0;
    for (int r = 0; r < rows && found < na_; ++r) {
      int column = -1, count = 0;
      for (int a = 0; a < na_; ++a)
        if (C(r, nv_ + a) != 0.0) column = a, ++count;
      if (count != 1 || row_[column] >= 0) continue;
      row_[column] = r;
      defines_[r] = 1;
      ++found;
    }
    if (found != na_) return false;
    for (int a = 0; a < na_; ++a) {
      const int r = row_[a];
      const double c = C(r, nv_ + a);
      T_.row(a).head(nv_) = -C.row(r).head(nv_) / c;
      T_.row(a).tail(nw_) = -C.row(r).tail(nw_) / c;
      t0_[a] = d[r] / c;
    }
    return T_.allFinite() && t0_.allFinite();
  }

  /// A row a_q qdd + a_tau tau + a_w w over x written over [qdd | w] with tau
  /// substituted: out = (a_q, a_w) + a_tau T. Returns a_tau t0, the constant
  /// that moves to the right-hand side. Allocation-free.
  template <typename Row, typename Out>
  double substitute(const Row& row, Out&& out) const {
    out.head(nv_) = row.head(nv_);
    out.tail(nw_) = row.tail(nw_);
    const auto a_tau = row.segment(nv_, na_);
    if (a_tau.isZero(0.0)) return 0.0;
    out.noalias() += a_tau * T_;
    return a_tau.dot(t0_);
  }

  /// Whether equality row r defines a torque (after a successful find()).
  bool defines(int r) const { return defines_[r] != 0; }
  const MatrixX& T() const { return T_; }   ///< na x (nv + nw)
  const VectorX& t0() const { return t0_; } ///< na

 private:
  int nv_ = 0, na_ = 0, nw_ = 0;
  MatrixX T_;
  VectorX t0_;
  std::vector<int> row_;       // actuated joint -> the equality row defining it
  std::vector<char> defines_;  // equality row -> defines a torque
};

}  // namespace hierarch::solvers
