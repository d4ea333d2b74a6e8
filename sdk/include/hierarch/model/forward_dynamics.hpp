#pragma once
#include "hierarch/model/kinematics.hpp"

namespace hierarch {

/// Joint accelerations qdd = M^-1 (tau - h) into data.ddq: CRBA (data.M, both
/// triangles), RNEA (data.nle) and the sparse LTL factorisation of M
/// (data.M_ltl, mass_matrix_ltl.hpp). Returns false, with data.ddq set to
/// zero, when M is not positive definite (a massless subtree). The O(n)
/// alternative that forms no M: articulatedBodyForwardDynamics
/// (articulated_body.hpp).
bool forwardDynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                     ConstVectorRef tau);

}  // namespace hierarch
