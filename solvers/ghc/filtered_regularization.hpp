#pragma once
// GHC's regularisation with the directions a task sees filtered out.
//
// The paper regularises every component of qdd'_k alike (w_r |qdd'_k|^2).
// On the directions the task sees that biases the task: its optimum is
// A qdd' = b - w_r (A A^T + w_r I)^-1 b, and with b = xdd* - Jdot v the
// drift term Jdot v is then not compensated, a steady error of about
// w_r |Jdot v| / (sigma^2 kp) while lower tasks keep the joints moving
// (K3 at w_r = 0.01: 5.5e-5 m on the top end effector, 3.7e-6 m at 1e-4).
//
// The filtered profile regularises qdd'_k with
//   w_r qdd'^T (I - A^T (A A^T + s^2 I)^-1 A) qdd'
// that is, along a right singular direction of A with singular value sigma,
// w_r s^2 / (sigma^2 + s^2): the full w_r on the directions A does not see
// (sigma = 0, as in the paper), continuously less as sigma grows past s, so
// a task far from singular is solved without bias and a task near a
// singularity is damped as in the paper (no switching at a threshold).
// A is the level's stacked rows, each task's scaled by sqrt(e_k). Rows that
// each select one coordinate (a posture task: one non-zero per row, in
// distinct columns) make A A^T diagonal: then the term is a diagonal update,
// w a_i^2 / (a_i^2 + s^2) at each selected column, without the Cholesky and
// products (H1's 32-row posture: the filtered profile's main cost).
// Allocation-free after configure().
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace hierarch::ghc {

class FilteredRegularization {
 public:
  void configure(int nv, int max_rows) {
    rows_ = Eigen::MatrixXd::Zero(std::max(max_rows, 1), nv);
    gram_ = Eigen::MatrixXd::Zero(std::max(max_rows, 1), std::max(max_rows, 1));
    column_.assign(std::max(max_rows, 1), -1);
    taken_.assign(nv, 0);
    count_ = 0;
  }

  /// Starts a level's rows.
  void clear() { count_ = 0; }
  /// Appends task rows A (m x nv), scaled by sqrt(e).
  template <typename Rows>
  void add(const Rows& A, double e) {
    const int m = static_cast<int>(A.rows());
    rows_.middleRows(count_, m) = std::sqrt(e) * A;
    count_ += m;
  }

  /// H_block -= w A^T (A A^T + s^2 I)^-1 A, over the rows added since clear().
  template <typename Block>
  void subtractSeen(Block&& H_block, double w, double s) {
    if (count_ == 0) return;
    if (selectsCoordinates()) {
      for (int i = 0; i < count_; ++i) {
        const double a2 = rows_(i, column_[i]) * rows_(i, column_[i]);
        H_block(column_[i], column_[i]) -= w * a2 / (a2 + s * s);
      }
      return;
    }
    auto A = rows_.topRows(count_);
    auto G = gram_.topLeftCorner(count_, count_);
    G.noalias() = A * A.transpose();
    G.diagonal().array() += s * s;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(G);
    llt.matrixL().solveInPlace(A);  // A <- L^-1 A, so A^T A = A^T G^-1 A
    H_block.noalias() -= w * A.transpose() * A;
  }

 private:
  // Whether every row has exactly one non-zero, each in its own column
  // (column_[i]: row i's).
  bool selectsCoordinates() {
    const int nv = static_cast<int>(rows_.cols());
    std::fill(taken_.begin(), taken_.end(), 0);
    for (int i = 0; i < count_; ++i) {
      int column = -1;
      for (int j = 0; j < nv; ++j) {
        if (rows_(i, j) == 0.0) continue;
        if (column >= 0) return false;
        column = j;
      }
      if (column < 0 || taken_[column]) return false;
      taken_[column] = 1;
      column_[i] = column;
    }
    return true;
  }

  Eigen::MatrixXd rows_, gram_;
  std::vector<int> column_;
  std::vector<char> taken_;
  int count_ = 0;
};

}  // namespace hierarch::ghc
