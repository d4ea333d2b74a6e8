#pragma once
// Rows that touch a single variable: a simple bound on one torque or one
// acceleration (torque and joint-velocity limits), a selection (a posture
// task's rows over the joints). For such a row a = a_j e_j^T, the product
// a Z is a_j Z.row(j): a scaled row copy, not a product. SingleEntryRows
// classifies the rows of a block once (analyse()), then forms A Z and A x
// with a copy for each single-entry row and products for the others: row by
// row when they are few, else one product of the rows gathered together.
// Rows with a few nonzeros (2 to kShortEntries: a friction-cone facet or a
// CoP bound over one contact's wrench) are short: among many dense rows (the
// gathered product) their rows of A Z are sums of their few scaled rows of Z
// instead of products over every variable.
//
// The single-entry rows' results are bitwise those of the full product (one
// nonzero term, the others exact zeros); the other rows' to rounding (the
// order of their sums may differ: a short row's terms are summed in column
// order, the blocked product's kernels split their sums). Allocation-free
// after reserve().
#include <algorithm>
#include <cmath>
#include <vector>

#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::solvers {

class SingleEntryRows {
 public:
  /// Blocks of up to max_rows rows over up to max_cols variables, products
  /// with up to max_directions columns.
  void reserve(int max_rows, int max_cols, int max_directions) {
    count_.assign(std::max(max_rows, 1), 0);
    entry_column_.assign(static_cast<std::size_t>(std::max(max_rows, 1)) * kShortEntries, 0);
    entry_value_ = VectorX::Zero(std::max(max_rows, 1) * kShortEntries);
    single_.reserve(std::max(max_rows, 1));
    zero_.reserve(std::max(max_rows, 1));
    short_.reserve(std::max(max_rows, 1));
    dense_.reserve(std::max(max_rows, 1));
    long_.reserve(std::max(max_rows, 1));
    gathered_ = MatrixX::Zero(std::max(max_rows, 1), std::max(max_cols, 1));
    product_ = MatrixX::Zero(std::max(max_rows, 1), std::max(max_directions, 1));
  }

  /// Classifies the rows of A (m x n, m and n within reserve()).
  void analyse(const Eigen::Ref<const MatrixX>& A) {
    rows_ = static_cast<int>(A.rows());
    std::fill(count_.begin(), count_.begin() + rows_, 0);
    for (int j = 0; j < A.cols(); ++j)  // column-major: the entries of each row in column order
      for (int i = 0; i < rows_; ++i) {
        if (A(i, j) == 0.0 || count_[i] > kShortEntries) continue;
        if (count_[i] < kShortEntries) {
          const int e = first(i) + count_[i];
          entry_column_[e] = j;
          entry_value_[e] = A(i, j);
        }
        ++count_[i];
      }
    single_.clear(), zero_.clear(), short_.clear(), dense_.clear(), long_.clear();  // within the reserved capacity
    for (int i = 0; i < rows_; ++i) {
      const int c = count_[i];
      if (c == 0) zero_.push_back(i);
      else if (c == 1) single_.push_back(i);
      else dense_.push_back(i);
      if (c > kShortEntries) long_.push_back(i);
      else if (c > 1) short_.push_back(i);
    }
  }

  int numRows() const { return rows_; }
  /// Rows with more than one nonzero (short or not).
  int numDense() const { return static_cast<int>(dense_.size()); }
  /// Rows with 2 to kShortEntries nonzeros.
  int numShort() const { return static_cast<int>(short_.size()); }
  /// Row i's single nonzero: its column (negative when row i has none or
  /// several) and its value (meaningful for a column >= 0 only).
  int column(int i) const { return count_[i] == 1 ? entry_column_[first(i)] : count_[i] == 0 ? kZeroRow : kDense; }
  double value(int i) const { return entry_value_[first(i)]; }

  /// out = A Z (A: the analysed rows, m x n; Z: n x r; out: m x r).
  void multiply(const Eigen::Ref<const MatrixX>& A, const Eigen::Ref<const MatrixX>& Z, Eigen::Ref<MatrixX> out) {
    const int r = static_cast<int>(Z.cols()), d = numDense();
    if (d == rows_ && d > kFewRows && short_.empty()) {
      out.noalias() = A * Z;
      return;
    }
    for (int k = 0; k < r; ++k) {  // column by column: Z and out are column-major
      const double* z = Z.col(k).data();
      double* o = out.col(k).data();
      for (const int i : single_) o[i] = entry_value_[first(i)] * z[entry_column_[first(i)]];
      for (const int i : zero_) o[i] = 0.0;
    }
    if (d == 0) return;
    if (d <= kFewRows) {  // a matrix-vector product per row: cheaper than a blocked product here
      for (const int i : dense_) out.row(i).noalias() = A.row(i) * Z;
      return;
    }
    // Many rows: the short ones by their few terms, the others gathered.
    for (int k = 0; k < r; ++k) {
      const double* z = Z.col(k).data();
      double* o = out.col(k).data();
      for (const int i : short_) {
        double sum = 0.0;
        for (int e = first(i); e < first(i) + count_[i]; ++e) sum += entry_value_[e] * z[entry_column_[e]];
        o[i] = sum;
      }
    }
    const int g = static_cast<int>(long_.size());
    if (g == 0) return;
    auto G = gathered_.topLeftCorner(g, A.cols());
    for (int k = 0; k < g; ++k) G.row(k) = A.row(long_[k]);
    auto P = product_.topLeftCorner(g, r);
    P.noalias() = G * Z;
    for (int k = 0; k < g; ++k) out.row(long_[k]) = P.row(k);
  }

  /// out = A x (A: the analysed rows; x: n entries; out: m entries).
  void multiply(const Eigen::Ref<const MatrixX>& A, const Eigen::Ref<const VectorX>& x, Eigen::Ref<VectorX> out) const {
    for (const int i : single_) out[i] = entry_value_[first(i)] * x[entry_column_[first(i)]];
    for (const int i : zero_) out[i] = 0.0;
    for (const int i : dense_) out[i] = A.row(i).dot(x);
  }

  /// The Euclidean norm of row i of the analysed A (|a_j| for a single-entry row).
  double rowNorm(const Eigen::Ref<const MatrixX>& A, int i) const {
    if (count_[i] == 0) return 0.0;
    return count_[i] > 1 ? A.row(i).norm() : std::abs(entry_value_[first(i)]);
  }

 private:
  static constexpr int kDense = -1, kZeroRow = -2;
  static int first(int i) { return i * kShortEntries; }  // row i's first entry in entry_column_, entry_value_
  // Rows up to this many are multiplied one by one (measured on tsid's 3-row Cartesian stages).
  static constexpr int kFewRows = 6;
  // A row with at most this many nonzeros is short (a 3-D force's friction facet, a CoP bound).
  static constexpr int kShortEntries = 4;
  int rows_ = 0;
  std::vector<int> count_;   // nonzeros per row, counted up to kShortEntries + 1
  std::vector<int> entry_column_;  // row i's first kShortEntries nonzeros: at i * kShortEntries, in column order
  VectorX entry_value_;
  std::vector<int> single_, zero_, dense_;  // rows with one nonzero, none, more
  std::vector<int> short_, long_;           // the dense rows split: 2 to kShortEntries nonzeros, more
  MatrixX gathered_, product_;
};

}  // namespace hierarch::solvers
