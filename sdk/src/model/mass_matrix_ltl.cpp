#include "hierarch/model/mass_matrix_ltl.hpp"

#include <cmath>

namespace hierarch {

// The factor is stored transposed, F = L^T, in the upper triangle of M_ltl:
// F(i, k) = L(k, i) for i = k or i a support of k, i.e. column k holds k's
// diagonal and the entries of its supports. The supports of k are runs of
// consecutive DoFs (data.support_run_start), walked as contiguous ranges:
// for (r = first; r >= 0; r = parent_dof[run_start[r]]) covers [run_start[r], r].

namespace {

/// y[lo..hi] -= s * x[lo..hi] over the supports of DoF `first` (and `first`).
void subtractOverSupports(const Data& data, int first, double s, const double* x, double* y) {
  for (int r = first; r >= 0; r = data.parent_dof[data.support_run_start[r]])
    for (int j = data.support_run_start[r]; j <= r; ++j) y[j] -= s * x[j];
}

/// x[supports of `first`, and first] . y[same].
double dotOverSupports(const Data& data, int first, const double* x, const double* y) {
  double sum = 0.0;
  for (int r = first; r >= 0; r = data.parent_dof[data.support_run_start[r]])
    for (int j = data.support_run_start[r]; j <= r; ++j) sum += x[j] * y[j];
  return sum;
}

}  // namespace

bool factorizeMassMatrixLtl(Data& data) {
  MatrixX& f = data.M_ltl;
  const std::vector<int>& parent = data.parent_dof;
  const std::vector<int>& run_start = data.support_run_start;
  const int n = static_cast<int>(f.rows());
  for (int k = 0; k < n; ++k)
    for (int r = k; r >= 0; r = parent[run_start[r]])
      for (int j = run_start[r]; j <= r; ++j) f(j, k) = data.M(j, k);
  // From the leaves up: take out DoF k, then update its supports' columns by
  // the outer product of column k (all within k's supports: no fill-in).
  for (int k = n - 1; k >= 0; --k) {
    if (!(f(k, k) > 0.0)) return false;
    const double d = std::sqrt(f(k, k));
    f(k, k) = d;
    double* fk = &f(0, k);
    for (int r = parent[k]; r >= 0; r = parent[run_start[r]])
      for (int j = run_start[r]; j <= r; ++j) fk[j] /= d;
    for (int r = parent[k]; r >= 0; r = parent[run_start[r]])
      for (int i = run_start[r]; i <= r; ++i) subtractOverSupports(data, i, fk[i], fk, &f(0, i));
  }
  return true;
}

void solveMassMatrixLtl(const Data& data, Eigen::Ref<VectorX> x) {
  const MatrixX& f = data.M_ltl;
  const int n = static_cast<int>(f.rows());
  double* y = x.data();
  // L^T y = x: from the leaves up, each y_k passes to its supports.
  for (int k = n - 1; k >= 0; --k) {
    y[k] /= f(k, k);
    if (data.parent_dof[k] >= 0) subtractOverSupports(data, data.parent_dof[k], y[k], &f(0, k), y);
  }
  // L z = y: from the root down, each z_k takes its supports'.
  for (int k = 0; k < n; ++k) {
    if (data.parent_dof[k] >= 0) y[k] -= dotOverSupports(data, data.parent_dof[k], &f(0, k), y);
    y[k] /= f(k, k);
  }
}

}  // namespace hierarch
