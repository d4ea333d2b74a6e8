#pragma once
// Forward dynamics by Featherstone's articulated-body algorithm: O(n), without
// forming or factorising M (compare forwardDynamics, forward_dynamics.hpp).
#include "hierarch/model/kinematics.hpp"

namespace hierarch {

/// Joint accelerations qdd = M^-1 (tau - h) into data.ddq, in three passes over
/// the bodies (velocities; articulated inertias from the leaves; accelerations
/// from the root). Also writes data.liMi, data.v, data.a_gf (accelerations with
/// gravity as a base acceleration) and the ABA fields of Data. Returns false,
/// with data.ddq set to zero, when a joint sees no inertia (a massless
/// subtree). Allocation-free.
bool articulatedBodyForwardDynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                    ConstVectorRef tau);

}  // namespace hierarch
