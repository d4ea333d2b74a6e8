#pragma once
// Collision shapes for a btMultiBody built by buildBulletMultiBody: every
// URDF <collision> element (box, sphere, cylinder; meshes are skipped) becomes
// a child of its link's compound shape, placed in the Bullet link frame
// (centre of mass, principal axes) through BulletMultiBody::urdf_M_bullet.
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <string>
#include <vector>

#include "hierarch/sandbox/bullet_multibody_builder.hpp"

namespace hierarch::sandbox {

struct BulletLinkColliders {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  /// One per Bullet link with collision geometry; the index of the link in `links`.
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<int> links;  ///< Bullet link index of each collider, -1 for the base.
  int skipped_meshes = 0;
};

/// Parses the URDF's collision geometry, attaches the colliders to
/// bullet.multibody and adds them to `world` (robot links collide with the
/// scene, not with each other). Throws ModelError when the file cannot be read.
BulletLinkColliders attachLinkColliders(BulletMultiBody& bullet, const std::string& urdf_path,
                                        btMultiBodyDynamicsWorld& world, double friction);

/// Adds one more primitive to Bullet link `link` (-1 the base), centred at
/// `link_M_shape` in the link's URDF frame: a child of the link's compound
/// when it has a collider, else the link's first collider (the robot still
/// does not collide with itself). `colliders` takes ownership of the shape.
void addLinkPrimitive(BulletMultiBody& bullet, BulletLinkColliders& colliders, btMultiBodyDynamicsWorld& world,
                      int link, std::unique_ptr<btCollisionShape> shape, const Transform& link_M_shape,
                      double friction);

}  // namespace hierarch::sandbox
