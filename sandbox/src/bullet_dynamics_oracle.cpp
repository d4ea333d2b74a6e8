#include "hierarch/sandbox/bullet_dynamics_oracle.hpp"

#include <Eigen/LU>

namespace hierarch::sandbox {

BulletDynamicsOracle::BulletDynamicsOracle(const Model& model, const std::string& urdf_path)
    : model_(model),
      bullet_(buildBulletMultiBody(urdf_path, model.base == BaseType::Fixed)),
      mapping_(model, bullet_, urdf_path) {
  btMultiBody& mb = *bullet_.multibody;
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setMaxCoordinateVelocity(1e30);
  mb.setUseGyroTerm(true);
}

VectorX BulletDynamicsOracle::forwardDynamics(const VectorX& q, const VectorX& v,
                                              const VectorX& tau, bool gravity) {
  btMultiBody& mb = *bullet_.multibody;
  mapping_.writeState(mb, q, v);
  mb.clearForcesAndTorques();
  if (gravity) mapping_.addGravity(mb, model_.gravity);
  mapping_.addGeneralizedForces(mb, q, tau);
  const int n = 6 + mb.getNumDofs();
  const VectorX before = Eigen::Map<const VectorX>(mb.getVelocityVector(), n);
  // With dt = 1 Bullet adds its accelerations to the velocities: read them back.
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(1.0, scratch_r_, scratch_v_, scratch_m_,
                                                          false, false, false);
  const VectorX delta = Eigen::Map<const VectorX>(mb.getVelocityVector(), n) - before;
  mapping_.writeState(mb, q, v);

  VectorX qdd = VectorX::Zero(model_.nv);
  mapping_.bulletToHierarchAcceleration(q, v, delta, mb, qdd);
  return qdd;
}

MatrixX BulletDynamicsOracle::massMatrix(const VectorX& q) {
  const VectorX zero = VectorX::Zero(model_.nv);
  MatrixX inverse(model_.nv, model_.nv);
  for (int k = 0; k < model_.nv; ++k)
    inverse.col(k) = forwardDynamics(q, zero, VectorX::Unit(model_.nv, k), false);
  const MatrixX m = inverse.partialPivLu().inverse();
  return 0.5 * (m + m.transpose());
}

VectorX BulletDynamicsOracle::nonLinearEffects(const VectorX& q, const VectorX& v,
                                               const MatrixX& mass_matrix) {
  return -mass_matrix * forwardDynamics(q, v, VectorX::Zero(model_.nv), true);
}

}  // namespace hierarch::sandbox
