#pragma once
// The generalized projector of GHC (Liu, Tan & Padois, "Generalized
// Hierarchical Control", §IV.B, Algorithms 1 and 2), shared by the `ghc` and
// `ghc-quasistatic` solver plugins:
//
//   P_i(alpha_i) = I - B_i^T alpha^s_{i,r} B_i
//
// The rows of the stacked task Jacobian J = [J_1; ...; J_nt] (every row of
// task j carries alpha_ij) are sorted by alpha_ij in descending order, stably
// (ties keep the task order); B_i is the orthonormal basis that Gram-Schmidt
// (with tolerance epsilon on the norm of the orthogonalised row) extracts from
// the sorted rows, `origin` the sorted-row indices of the rows it kept, and
// alpha^s_{i,r} the alphas of those rows.
//
// Exactness-preserving shortcuts:
//  * every row of a task shares alpha_ij, so sorting the tasks (not the rows)
//    is the same stable sort;
//  * rows with alpha_ij = 0 are sorted last, so any basis vector they create
//    enters P_i with weight 0: Gram-Schmidt stops at the first zero alpha
//    (a task with no positive alpha has P_i = I and no Gram-Schmidt at all);
//  * the sort is redone only when alpha changes (setAlpha marks it dirty);
//    the basis depends on the Jacobians and is recomputed by compute().
// Nothing here allocates after configure().
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <string>

#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/priorities.hpp"

namespace hierarch::ghc {

class GeneralizedProjectors {
 public:
  /// dims[k]: rows of task k (0 for a task with no Jacobian rows, e.g. a
  /// wrench task: it takes part in no projector and gets P = I).
  void configure(int nv, const std::vector<int>& dims) {
    nv_ = nv;
    nt_ = static_cast<int>(dims.size());
    dims_ = dims;
    offsets_.assign(nt_, 0);
    int rows = 0;
    for (int k = 0; k < nt_; ++k) offsets_[k] = rows, rows += dims_[k];
    rows_ = rows;
    alpha_ = Eigen::MatrixXd::Zero(nt_, nt_);
    order_.assign(nt_, std::vector<int>(nt_, 0));
    positive_.assign(nt_, 0);
    identity_.assign(nt_, 1);
    rank_.assign(nt_, 0);
    origin_.assign(nt_, std::vector<int>(std::min(rows_, nv_) + 1, -1));
    previous_origin_ = origin_;
    P_.assign(nt_, Eigen::MatrixXd::Identity(nv_, nv_));
    B_ = Eigen::MatrixXd::Zero(std::max(1, std::min(rows_, nv_)), nv_);
    W_ = B_;
    row_ = Eigen::VectorXd::Zero(nv_);
    weights_ = Eigen::VectorXd::Zero(std::max(1, std::min(rows_, nv_)));
    dirty_ = true;
  }

  int numTasks() const { return nt_; }
  double alpha(int i, int j) const { return alpha_(i, j); }
  const Eigen::MatrixXd& alphaMatrix() const { return alpha_; }
  void setAlpha(int i, int j, double a) {
    if (alpha_(i, j) != a) alpha_(i, j) = a, dirty_ = true;
  }

  /// Recomputes every P_i for the stacked Jacobian (rows_ x nv, task k's rows
  /// at offset(k)). Allocation-free.
  void compute(const Eigen::MatrixXd& J, double epsilon) {
    if (dirty_) sortOrders();
    origin_changed_ = false;
    for (int i = 0; i < nt_; ++i) {
      Eigen::MatrixXd& P = P_[i];
      if (positive_[i] == 0) {
        if (!identity_[i]) P.setIdentity(), identity_[i] = 1;
        if (rank_[i] != 0) origin_changed_ = true;
        rank_[i] = 0;
        continue;
      }
      // Algorithm 2 on the sorted rows of the tasks with alpha_ij > 0.
      int r = 0, sorted_row = 0;
      for (int s = 0; s < positive_[i] && r < nv_; ++s) {
        const int j = order_[i][s];
        for (int k = 0; k < dims_[j] && r < nv_; ++k, ++sorted_row) {
          row_ = J.row(offsets_[j] + k).transpose();
          // Modified Gram-Schmidt, twice ("twice is enough") for an
          // orthogonality at rounding level.
          for (int pass = 0; pass < 2; ++pass)
            for (int b = 0; b < r; ++b) row_ -= B_.row(b).dot(row_) * B_.row(b).transpose();
          const double norm = row_.norm();
          if (norm > epsilon) {
            B_.row(r) = row_.transpose() / norm;
            weights_[r] = alpha_(i, j);
            if (origin_[i][r] != sorted_row) origin_changed_ = true;
            origin_[i][r] = sorted_row;
            ++r;
          }
        }
      }
      if (r != rank_[i]) origin_changed_ = true;
      rank_[i] = r;
      P.setIdentity();
      identity_[i] = 0;
      if (r > 0) {
        W_.topRows(r) = weights_.head(r).asDiagonal() * B_.topRows(r);
        P.noalias() -= B_.topRows(r).transpose() * W_.topRows(r);
      }
    }
  }

  const Eigen::MatrixXd& P(int i) const { return P_[i]; }
  /// True when P_i is exactly the identity (no task has alpha_ij > 0).
  bool isIdentity(int i) const { return identity_[i] != 0; }
  int rank(int i) const { return rank_[i]; }
  /// Sorted-row indices kept by Gram-Schmidt for task i (rank(i) of them);
  /// rows of tasks with alpha_ij = 0 are never listed (their weight is 0).
  const std::vector<int>& origin(int i) const { return origin_[i]; }
  /// Whether the last compute() changed any origin or rank.
  bool originChanged() const { return origin_changed_; }
  int offset(int k) const { return offsets_[k]; }
  int rows() const { return rows_; }

 private:
  // Stable descending sort of the tasks by alpha_ij (insertion sort: no
  // allocation, nt is small), and the count of positive alphas.
  void sortOrders() {
    for (int i = 0; i < nt_; ++i) {
      std::vector<int>& o = order_[i];
      int n = 0;
      for (int j = 0; j < nt_; ++j)
        if (dims_[j] > 0) o[n++] = j;
      for (int a = 1; a < n; ++a) {
        const int t = o[a];
        int b = a - 1;
        while (b >= 0 && alpha_(i, o[b]) < alpha_(i, t)) o[b + 1] = o[b], --b;
        o[b + 1] = t;
      }
      int p = 0;
      while (p < n && alpha_(i, o[p]) > 0.0) ++p;
      positive_[i] = p;
    }
    dirty_ = false;
  }

  int nv_ = 0, nt_ = 0, rows_ = 0;
  std::vector<int> dims_, offsets_;
  Eigen::MatrixXd alpha_;
  std::vector<std::vector<int>> order_;
  std::vector<int> positive_;
  std::vector<char> identity_;
  std::vector<int> rank_;
  std::vector<std::vector<int>> origin_, previous_origin_;
  std::vector<Eigen::MatrixXd> P_;
  Eigen::MatrixXd B_, W_;
  Eigen::VectorXd row_, weights_;
  bool dirty_ = true, origin_changed_ = false;
};

}  // namespace hierarch::ghc
