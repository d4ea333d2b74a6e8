#include "hierarch/sandbox/bullet_multibody_builder.hpp"

#include <Eigen/Eigenvalues>
#include <fstream>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "hierarch/model/model_error.hpp"

namespace hierarch::sandbox {
namespace {

Transform toTransform(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                pose.rotation.z);
  return Transform(quat.normalized().toRotationMatrix(),
                   Vector3(pose.position.x, pose.position.y, pose.position.z));
}

btVector3 toBullet(const Vector3& x) { return btVector3(x.x(), x.y(), x.z()); }

btQuaternion toBulletQuaternion(const Matrix3& r) {
  const Eigen::Quaterniond quat(r);
  return btQuaternion(quat.x(), quat.y(), quat.z(), quat.w());
}

struct LinkInertial {
  double mass = 0.0;
  Vector3 principal_moments = Vector3::Zero();
  Transform link_M_inertial;  ///< Principal-axes frame at the CoM, in the link frame.
};

LinkInertial principalInertial(const urdf::Link& link) {
  LinkInertial out;
  if (!link.inertial) return out;
  const urdf::Inertial& in = *link.inertial;
  Matrix3 tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(tensor);
  Matrix3 axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  const Transform origin = toTransform(in.origin);
  out.mass = in.mass;
  out.principal_moments = eig.eigenvalues().cwiseMax(0.0);
  out.link_M_inertial = Transform(origin.rotation * axes, origin.translation);
  return out;
}

class MultiBodyAssembler {
 public:
  MultiBodyAssembler(const urdf::ModelInterface& urdf, BulletMultiBody& out) : urdf_(urdf), out_(out) {}

  /// DFS preorder list of (link, joint to parent, parent bullet index).
  void collect(const urdf::LinkConstSharedPtr& link, int parent_index) {
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      const int index = static_cast<int>(order_.size());
      order_.push_back({child, joint, parent_index});
      collect(child, index);
    }
  }

  void assemble(const urdf::LinkConstSharedPtr& root, const std::string& source) {
    collect(root, -1);
    const int n = static_cast<int>(order_.size());
    inertials_.resize(n + 1);
    inertials_[0] = principalInertial(*root);
    for (int i = 0; i < n; ++i) inertials_[i + 1] = principalInertial(*order_[i].link);

    out_.multibody = std::make_unique<btMultiBody>(n, inertials_[0].mass,
                                                   toBullet(inertials_[0].principal_moments),
                                                   out_.fixed_base, false);
    out_.base_link = root->name;
    out_.link_names.clear();
    out_.urdf_M_bullet.clear();
    out_.masses.clear();
    out_.urdf_M_bullet.push_back(inertials_[0].link_M_inertial);
    out_.masses.push_back(inertials_[0].mass);

    for (int i = 0; i < n; ++i) {
      const Entry& e = order_[i];
      const LinkInertial& child = inertials_[i + 1];
      const LinkInertial& parent = inertials_[e.parent + 1];
      const Transform parent_M_joint = toTransform(e.joint->parent_to_joint_origin_transform);
      const Matrix3& r_parent = parent.link_M_inertial.rotation;
      const Matrix3& r_child = child.link_M_inertial.rotation;
      // Orientation of the child's Bullet frame in the parent's Bullet frame at q = 0.
      const Matrix3 parent_R_child = r_parent.transpose() * parent_M_joint.rotation * r_child;
      const btQuaternion rot_parent_to_this = toBulletQuaternion(parent_R_child.transpose());
      const btVector3 parent_com_to_pivot = toBullet(
          r_parent.transpose() * (parent_M_joint.translation - parent.link_M_inertial.translation));
      const btVector3 pivot_to_com = toBullet(r_child.transpose() * child.link_M_inertial.translation);
      const btVector3 inertia = toBullet(child.principal_moments);
      const Vector3 axis_urdf(e.joint->axis.x, e.joint->axis.y, e.joint->axis.z);
      switch (e.joint->type) {
        case urdf::Joint::FIXED:
          out_.multibody->setupFixed(i, child.mass, inertia, e.parent, rot_parent_to_this,
                                     parent_com_to_pivot, pivot_to_com, true);
          out_.fixed_joint_links[e.joint->name] = i;
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          out_.multibody->setupRevolute(i, child.mass, inertia, e.parent, rot_parent_to_this,
                                        toBullet(r_child.transpose() * axis_urdf.normalized()),
                                        parent_com_to_pivot, pivot_to_com, true);
          out_.joint_links[e.joint->name] = i;
          break;
        case urdf::Joint::PRISMATIC:
          out_.multibody->setupPrismatic(i, child.mass, inertia, e.parent, rot_parent_to_this,
                                         toBullet(r_child.transpose() * axis_urdf.normalized()),
                                         parent_com_to_pivot, pivot_to_com, true);
          out_.joint_links[e.joint->name] = i;
          break;
        default:
          throw ModelError(source + ": joint '" + e.joint->name +
                           "': type not supported by the Bullet builder");
      }
      out_.link_names.push_back(e.link->name);
      out_.urdf_M_bullet.push_back(child.link_M_inertial);
      out_.masses.push_back(child.mass);
    }
    out_.multibody->finalizeMultiDof();
    out_.multibody->setHasSelfCollision(false);
  }

 private:
  struct Entry {
    urdf::LinkConstSharedPtr link;
    urdf::JointSharedPtr joint;
    int parent;
  };
  const urdf::ModelInterface& urdf_;
  BulletMultiBody& out_;
  std::vector<Entry> order_;
  std::vector<LinkInertial> inertials_;
};

}  // namespace

BulletMultiBody buildBulletMultiBody(const std::string& urdf_path, bool fixed_base) {
  std::ifstream file(urdf_path);
  if (!file) throw ModelError(urdf_path + ": cannot open the file");
  std::stringstream content;
  content << file.rdbuf();
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(content.str());
  if (!urdf || !urdf->getRoot()) throw ModelError(urdf_path + ": not a valid URDF");
  BulletMultiBody out;
  out.fixed_base = fixed_base;
  MultiBodyAssembler(*urdf, out).assemble(urdf->getRoot(), urdf_path);
  return out;
}

}  // namespace hierarch::sandbox
