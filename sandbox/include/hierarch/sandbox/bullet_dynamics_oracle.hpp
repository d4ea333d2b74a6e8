#pragma once
// Bullet's articulated-body algorithm as an independent oracle for Hierarch's
// rigid-body dynamics: it maps a Hierarch state (q, v, generalised forces) onto
// a btMultiBody built from the same URDF and returns Bullet's accelerations in
// Hierarch's coordinates. Link damping and velocity clamping are switched off.
#include "hierarch/model/model.hpp"
#include "hierarch/sandbox/bullet_multibody_builder.hpp"
#include "hierarch/sandbox/bullet_state_mapping.hpp"

namespace hierarch::sandbox {

class BulletDynamicsOracle {
 public:
  BulletDynamicsOracle(const Model& model, const std::string& urdf_path);

  /// qdd under generalised forces tau (nv: base wrench in the base frame, then
  /// joint torques), with or without gravity.
  VectorX forwardDynamics(const VectorX& q, const VectorX& v, const VectorX& tau, bool gravity);

  /// M(q), from the columns of M^-1 that nv Bullet forward-dynamics calls give.
  MatrixX massMatrix(const VectorX& q);

  /// h(q, v) = -M(q) qdd(q, v, tau = 0).
  VectorX nonLinearEffects(const VectorX& q, const VectorX& v, const MatrixX& mass_matrix);

 private:
  const Model& model_;
  BulletMultiBody bullet_;
  BulletStateMapping mapping_;  ///< The Hierarch <-> Bullet conventions.
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
};

}  // namespace hierarch::sandbox
