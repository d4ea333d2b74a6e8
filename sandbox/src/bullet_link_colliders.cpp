#include "hierarch/sandbox/bullet_link_colliders.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <fstream>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "hierarch/model/model_error.hpp"

namespace hierarch::sandbox {
namespace {

Transform toTransform(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return Transform(quat.normalized().toRotationMatrix(), Vector3(pose.position.x, pose.position.y, pose.position.z));
}

btTransform toBullet(const Transform& t) {
  const Eigen::Quaterniond quat(t.rotation);
  return btTransform(btQuaternion(quat.x(), quat.y(), quat.z(), quat.w()),
                     btVector3(t.translation.x(), t.translation.y(), t.translation.z()));
}

/// A Bullet primitive for a URDF geometry (nullptr for meshes).
std::unique_ptr<btCollisionShape> primitive(const urdf::Geometry& geometry) {
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      return std::make_unique<btBoxShape>(btVector3(box.dim.x / 2, box.dim.y / 2, box.dim.z / 2));
    }
    case urdf::Geometry::SPHERE:
      return std::make_unique<btSphereShape>(static_cast<const urdf::Sphere&>(geometry).radius);
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      return std::make_unique<btCylinderShapeZ>(btVector3(c.radius, c.radius, c.length / 2));
    }
    default:
      return nullptr;
  }
}

/// A collider for Bullet link l with `compound` as its shape, in `world`.
void registerCollider(BulletMultiBody& bullet, BulletLinkColliders& out, btMultiBodyDynamicsWorld& world, int l,
                      std::unique_ptr<btCompoundShape> compound, double friction) {
  btMultiBody& mb = *bullet.multibody;
  auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, l);
  collider->setCollisionShape(compound.get());
  collider->setFriction(friction);
  const bool is_static = l < 0 && bullet.fixed_base;
  if (is_static) collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  world.addCollisionObject(collider.get(),
                           is_static ? int(btBroadphaseProxy::StaticFilter) : int(btBroadphaseProxy::DefaultFilter),
                           is_static ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                     : int(btBroadphaseProxy::AllFilter));
  if (l < 0)
    mb.setBaseCollider(collider.get());
  else
    mb.getLink(l).m_collider = collider.get();
  out.shapes.push_back(std::move(compound));
  out.colliders.push_back(std::move(collider));
  out.links.push_back(l);
}

}  // namespace

BulletLinkColliders attachLinkColliders(BulletMultiBody& bullet, const std::string& urdf_path,
                                        btMultiBodyDynamicsWorld& world, double friction) {
  std::ifstream file(urdf_path);
  if (!file) throw ModelError(urdf_path + ": cannot open the file");
  std::stringstream content;
  content << file.rdbuf();
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(content.str());
  if (!urdf) throw ModelError(urdf_path + ": not a valid URDF");

  BulletLinkColliders out;
  btMultiBody& mb = *bullet.multibody;
  // The robot's links collide with the scene, not with one another: the
  // models' collision primitives are coarse and overlap between non-adjacent
  // links (hip and thigh boxes, shank and foot), which Bullet would resolve as
  // violent self-contacts at the first step.
  mb.setHasSelfCollision(false);
  for (int l = -1; l < mb.getNumLinks(); ++l) {
    const std::string& name = l < 0 ? bullet.base_link : bullet.link_names[l];
    const urdf::LinkConstSharedPtr link = urdf->getLink(name);
    if (!link || link->collision_array.empty()) continue;
    auto compound = std::make_unique<btCompoundShape>();
    const Transform bullet_M_urdf = bullet.urdf_M_bullet[l + 1].inverse();
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      std::unique_ptr<btCollisionShape> shape = primitive(*c->geometry);
      if (!shape) {
        ++out.skipped_meshes;
        continue;
      }
      compound->addChildShape(toBullet(bullet_M_urdf * toTransform(c->origin)), shape.get());
      out.shapes.push_back(std::move(shape));
    }
    if (compound->getNumChildShapes() == 0) continue;
    registerCollider(bullet, out, world, l, std::move(compound), friction);
  }
  return out;
}

void addLinkPrimitive(BulletMultiBody& bullet, BulletLinkColliders& colliders, btMultiBodyDynamicsWorld& world,
                      int link, std::unique_ptr<btCollisionShape> shape, const Transform& link_M_shape,
                      double friction) {
  const btTransform placement = toBullet(bullet.urdf_M_bullet[link + 1].inverse() * link_M_shape);
  btCollisionShape* raw = shape.get();
  colliders.shapes.push_back(std::move(shape));
  for (std::size_t i = 0; i < colliders.links.size(); ++i) {
    if (colliders.links[i] != link) continue;
    btMultiBodyLinkCollider& collider = *colliders.colliders[i];
    static_cast<btCompoundShape*>(collider.getCollisionShape())->addChildShape(placement, raw);
    world.updateSingleAabb(&collider);
    return;
  }
  auto compound = std::make_unique<btCompoundShape>();
  compound->addChildShape(placement, raw);
  registerCollider(bullet, colliders, world, link, std::move(compound), friction);
}

}  // namespace hierarch::sandbox
