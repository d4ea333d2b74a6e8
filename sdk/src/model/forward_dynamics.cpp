#include "hierarch/model/forward_dynamics.hpp"

#include "hierarch/model/crba.hpp"
#include "hierarch/model/mass_matrix_ltl.hpp"
#include "hierarch/model/rnea.hpp"

namespace hierarch {

bool forwardDynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                     ConstVectorRef tau) {
  crba(model, data, q);
  nonLinearEffects(model, data, q, v);
  if (!factorizeMassMatrixLtl(data)) {
    data.ddq.setZero();
    return false;
  }
  data.ddq = tau - data.nle;
  solveMassMatrixLtl(data, data.ddq);
  return true;
}

}  // namespace hierarch
