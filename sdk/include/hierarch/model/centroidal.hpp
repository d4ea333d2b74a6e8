#pragma once
// Centroidal momentum h_G = A_G(q) v: [linear momentum; angular momentum about
// the centre of mass], world axes (Orin, Goswami & Lee 2013).
#include "hierarch/model/kinematics.hpp"

namespace hierarch {

/// A_G (6 x nv) into data.Ag; also updates data.com, data.oMi, data.J and
/// data.composite_world (not the frames).
const Matrix6X& centroidalMomentumMatrix(const Model& model, Data& data, ConstVectorRef q);

/// h_G = A_G v.
Vector6 centroidalMomentum(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

/// A_G_dot v: the rate of centroidal momentum at zero joint acceleration.
Vector6 centroidalMomentumDrift(const Model& model, Data& data, ConstVectorRef q,
                                ConstVectorRef v);

}  // namespace hierarch
