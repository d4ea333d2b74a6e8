#pragma once
#include "hierarch/model/kinematics.hpp"

namespace hierarch {

/// Joint-space inertia matrix M(q) by the composite rigid-body algorithm;
/// returns data.M (both triangles filled). Also updates data.oMi, data.J and
/// data.composite_world (not the frames).
const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q);

/// The same, filling only the upper triangle of data.M (diagonal included);
/// the strict lower triangle is left as it was. For readers of one triangle:
/// the LTL factorisation (mass_matrix_ltl.hpp), selfadjointView<Eigen::Upper>.
/// data.M.selfadjointView<Eigen::Upper>() is then M.
const MatrixX& crbaUpperTriangle(const Model& model, Data& data, ConstVectorRef q);

}  // namespace hierarch
