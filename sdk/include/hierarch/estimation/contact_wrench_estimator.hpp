#pragma once
// Estimation of contact wrenches and joint torques from F/T sensors
// (Del Prete et al. 2012; Nori et al. 2015, §3.2). See docs/estimation.md.
//
// The tree is cut at its sensors (SensorSubTrees). On each sub-tree S, the
// Newton-Euler balance, summed over its bodies and written at the sub-tree
// root frame r, is
//
//   sum_{i in S} X*_{r<-i} (I_i a_i + v_i x* I_i v_i - I_i a_g)
//     = w_root_sensor - sum_{leaf sensors k} X*_{r<-k} w_k + sum_{contacts c} X*_{r<-c} w_c,
//
// (a_g the gravity acceleration): six equations A_S x_S = b_S in the unknowns
// x_S of the sub-tree's contacts, solved by the minimum-norm least-squares
// solution x_S = A_S^+ b_S. The joint torques then follow from a backward
// Newton-Euler pass in which each sensor body transmits its measured wrench.
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "hierarch/estimation/sensor_sub_trees.hpp"
#include "hierarch/model/data.hpp"
#include "hierarch/model/kinematics.hpp"

namespace hierarch {

/// What a contact can transmit; the unknowns are in the contact frame's axes.
enum class ContactType {
  Wrench,       ///< Full wrench [force; moment about the frame origin]: 6 unknowns.
  Force,        ///< Pure force at the frame origin: 3 unknowns.
  NormalForce,  ///< Force of unknown magnitude along a given direction: 1 unknown.
};

struct ContactSpec {
  std::string frame;                   ///< Frame at the contact point (Model::frameIndex).
  ContactType type = ContactType::Wrench;
  Vector3 normal = Vector3::UnitZ();   ///< NormalForce: force direction, frame axes.
};

int contactUnknowns(ContactType type);

class ContactWrenchEstimator {
 public:
  /// Sensors by joint name (SensorSubTrees), contacts by frame. Throws
  /// ModelError for an unknown frame or sensor joint, std::invalid_argument for
  /// a zero normal or a contact on the root sub-tree of a fixed-base model
  /// (whose balance holds the unknown reaction of the world). `model` must
  /// outlive the estimator.
  ContactWrenchEstimator(const Model& model, const std::vector<std::string>& sensor_joints,
                         const std::vector<ContactSpec>& contacts);

  /// Estimates at the state (q, v, qdd) from the sensor readings, one column
  /// per sensor in the order of sensor_joints (FtSensor: wrench of the parent
  /// side on the child side, sensor frame). Throws std::invalid_argument on
  /// wrong dimensions. Allocation-free.
  void estimate(ConstVectorRef q, ConstVectorRef v, ConstVectorRef qdd,
                const Eigen::Ref<const Matrix6X>& sensor_wrenches);

  int numContacts() const { return static_cast<int>(contacts_.size()); }
  int numUnknowns() const { return static_cast<int>(unknowns_.size()); }
  const SensorSubTrees& subTrees() const { return sub_trees_; }

  /// Estimated wrench of contact k on the robot, [force; moment about the
  /// contact frame origin], contact-frame axes.
  const Vector6& contactWrench(int k) const { return contacts_[k].wrench; }
  /// All unknowns stacked in contact order (6, 3 or 1 per contact).
  const VectorX& unknowns() const { return unknowns_; }
  /// Sub-tree of contact k.
  int contactSubTree(int k) const { return contacts_[k].sub_tree; }
  /// Joint torques (size nv). For a floating base the first six entries are the
  /// base wrench left unexplained by the root sub-tree's balance (zero when the
  /// readings are consistent). The root entries of a fixed base are absent.
  const VectorX& jointTorques() const { return tau_; }
  /// ||A_S x_S - b_S|| of sub-tree s (force and moment rows unweighted).
  double residual(int s) const { return solves_[s].residual; }
  /// Rank of A_S (numerical), how many independent directions the contacts of
  /// sub-tree s can explain; fewer unknowns than rank mean non-uniqueness.
  int rank(int s) const { return solves_[s].rank; }

 private:
  struct Contact {
    int frame = 0, body = 0, sub_tree = 0, offset = 0, size = 0;
    ContactType type = ContactType::Wrench;
    Vector3 normal = Vector3::UnitZ();
    Vector6 wrench = Vector6::Zero();
  };
  struct Solve {
    std::vector<int> contacts;  ///< Contact indices in this sub-tree.
    Matrix6X a;                 ///< 6 x unknowns of the sub-tree.
    VectorX x;
    Vector6 b = Vector6::Zero();
    double residual = 0.0;
    int rank = 0;
  };

  const Model& model_;
  Data data_;
  SensorSubTrees sub_trees_;
  std::vector<Contact> contacts_;
  std::vector<Solve> solves_;
  std::vector<Vector6> body_force_;  ///< Per body: I a_g + v x* I v (body frame).
  std::vector<Vector6> joint_force_;
  VectorX unknowns_, tau_;
  Eigen::SelfAdjointEigenSolver<Matrix6> eig_;
};

}  // namespace hierarch
