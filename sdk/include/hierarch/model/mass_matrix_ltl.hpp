#pragma once
// Featherstone's LTL factorisation M = L^T L (L lower triangular), which keeps
// the branch-induced sparsity of M: L(k, i) is nonzero only where i is k or a
// DoF that supports k (data.parent_dof). O(n d^2) for depth d, no fill-in.
#include "hierarch/model/data.hpp"

namespace hierarch {

/// Factorises the M in the upper triangle of data.M (crba or
/// crbaUpperTriangle) into data.M_ltl. Returns false when M is not positive
/// definite (a massless subtree). Allocation-free.
bool factorizeMassMatrixLtl(Data& data);

/// x := M^-1 x with the factor of factorizeMassMatrixLtl. Allocation-free.
void solveMassMatrixLtl(const Data& data, Eigen::Ref<VectorX> x);

}  // namespace hierarch
