#pragma once
// The closed-loop plant: a btMultiBodyDynamicsWorld (double precision) with
// the robot built from its URDF (buildBulletMultiBody, colliders from the
// URDF's collision geometry) and the scene objects. Torque control: each
// period the caller reads (q, v), computes the torques, applies them, and the
// world advances by `period` (physics_substeps Bullet steps of period / substeps,
// the torques held). The conversions between
// Bullet and Hierarch's conventions are BulletStateMapping's. step() and the
// queries do not allocate.
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointFeedback.h>

#include <memory>
#include <string>
#include <vector>

#include "hierarch/model/model.hpp"
#include "hierarch/problem/robot_state.hpp"
#include "hierarch/sandbox/bullet_link_colliders.hpp"
#include "hierarch/sandbox/bullet_multibody_builder.hpp"
#include "hierarch/sandbox/bullet_state_mapping.hpp"
#include "hierarch/sandbox/normal_force_source.hpp"
#include "hierarch/sandbox/robot_collider.hpp"
#include "hierarch/sandbox/scene_object.hpp"
#include "hierarch/sandbox/spring_table.hpp"

namespace hierarch::sandbox {

struct SimulationOptions {
  double period = 0.001;  ///< The controller's control period (s): one step() advances the world by it.
  /// Bullet steps of period / substeps within one step(), the torques and
  /// external forces held over the period (a zero-order hold on a finer
  /// plant integration). 1: one Bullet step of `period`.
  int substeps = 1;
  bool gravity = true;    ///< The model's gravity vector, or none.
  double robot_friction = 0.8;
  /// Bullet joint-limit constraints at the URDF's position limits (the
  /// robot's end stops), for every joint with finite limits.
  bool joint_end_stops = true;
};

class SimulationWorld : public NormalForceSource {
 public:
  /// Throws std::runtime_error when Bullet is not built in double precision,
  /// ModelError when the URDF does not match the model.
  SimulationWorld(const Model& model, const std::string& urdf_path, const SimulationOptions& options);
  ~SimulationWorld() override;
  SimulationWorld(const SimulationWorld&) = delete;
  SimulationWorld& operator=(const SimulationWorld&) = delete;

  /// Adds a scene object; returns its index. Names must be unique.
  int addObject(const SceneObjectSpec& spec);
  int numObjects() const { return static_cast<int>(objects_.size()); }
  int objectIndex(const std::string& name) const;  ///< -1 when absent
  const SceneObjectSpec& object(int index) const { return objects_[index].spec; }
  /// The spring table of object `index`, nullptr for other objects.
  const SpringTable* springTable(int index) const { return objects_[index].table.get(); }

  void setRobotState(const RobotState& state);
  /// Writes q and v (already sized nq, nv).
  void readRobotState(RobotState& state) const;
  /// Actuated joint torques for the next step (size model.numActuated()).
  void setTorques(const VectorX& tau);
  /// Advances the world by `period`: `substeps` Bullet steps, each with the
  /// torques, the spring forces and the external force.
  void step();
  /// An external force (N, world axes) on a robot link (robotLink(), >= -1),
  /// applied at `point` (world) during every following step until cleared.
  void setExternalForce(int robot_link, const Vector3& force, const Vector3& point);
  void clearExternalForce() { external_link_ = kNoLink; }
  double time() const { return time_; }
  double period() const { return options_.period; }
  /// The length of one Bullet step: period / substeps. Contact forces are
  /// the last Bullet step's impulses divided by it.
  double substepLength() const { return options_.period / options_.substeps; }

  /// A scenario's `robot_colliders:` entry: the primitive on the Bullet link
  /// of spec.frame (a URDF link), at spec.pose in that link's frame, with the
  /// robot's friction; added to the link's URDF colliders, if any (the link
  /// then carries the frame's contacts, robotContactLink). Throws ModelError
  /// for an unknown frame. Call before stepping (it allocates).
  void addRobotCollider(const RobotColliderSpec& spec);

  /// Bullet link of a robot frame (a URDF link name); -1 the base; -2 unknown.
  int robotLink(const std::string& frame) const { return mapping_.linkOfUrdfLink(frame); }
  /// The link whose collider carries a frame's contacts: the frame's own
  /// link, or its nearest ancestor with a collider (a sole or tool frame is a
  /// collider-less fixed link of the body that touches). -2 when unknown.
  int robotContactLink(const std::string& frame) const;
  /// World pose of a robot frame's URDF link (from Bullet).
  Transform linkPose(int robot_link) const { return mapping_.urdfLinkPose(*robot_.multibody, robot_link); }
  /// Sum of the normal contact forces (N) between the object and one robot
  /// link (robot_link >= -1) or the whole robot (robot_link = kAllLinks), from
  /// the dispatcher's persistent manifolds of the last step.
  static constexpr int kAllLinks = -100;
  double normalContactForce(int robot_link, int object) const override;
  /// Total contact force (N, world axes) that the object exerts on one robot
  /// link (or on the whole robot, kAllLinks): normal and friction impulses of
  /// the last step's manifold points divided by the period. `centroid`, when
  /// given, receives the force-weighted mean of the contact points (world),
  /// the origin when there is no force.
  Vector3 contactForce(int robot_link, int object, Vector3* centroid = nullptr) const;

  /// One robot link's share of an object's contact in the last step.
  struct LinkContact {
    Vector3 force = Vector3::Zero();  ///< Normal and friction impulses / period (N, world axes), on the robot.
    Vector3 point = Vector3::Zero();  ///< Normal-impulse-weighted mean of its contact points (world).
    double normal_impulse = 0.0;      ///< Sum of the points' normal impulses (the weight of `point`).
  };
  /// Number of Bullet links of the robot, the base included (robot link l is index l + 1).
  int numRobotLinks() const { return robot_.multibody->getNumLinks() + 1; }
  /// The contact of `object` with every robot link in the last step:
  /// per_link[l + 1] for Bullet link l (-1 the base); per_link must have
  /// numRobotLinks() entries, all overwritten (zero without contact). Does not
  /// allocate.
  void linkContacts(int object, std::vector<LinkContact>& per_link) const;

  /// Six-axis F/T sensor at a URDF fixed joint (docs/estimation.md §5).
  /// Returns its index. Throws ModelError when the name is not a fixed joint
  /// of the URDF, std::invalid_argument when it is added twice. Call before
  /// stepping (it allocates; step() does not).
  int addFtSensor(const std::string& fixed_joint);
  int numFtSensors() const { return static_cast<int>(ft_sensors_.size()); }
  const std::string& ftSensorJoint(int sensor) const { return ft_sensors_[sensor].joint; }
  /// Reading of the last step: the wrench [force; moment] that the parent
  /// side exerts on the child side, moment about the sensor frame origin (the
  /// child link's URDF frame), in its axes — ContactWrenchEstimator's
  /// convention. Zero before the first step.
  ///
  /// A simulated sensor computed from Bullet's own state, not from Bullet's
  /// joint feedback (wrong in Bullet 3.24, see bulletJointFeedback): the
  /// Newton–Euler balance of every Bullet link beyond the sensor (the
  /// child link and all its descendants, further sensors included), with
  /// Bullet's link masses and principal inertias, poses and velocities after
  /// the step, accelerations by finite differences of Bullet's link
  /// velocities over the step, Bullet's gravity, and the contact forces of
  /// the step's manifold points on those links (normal and friction impulses
  /// / period, at the points), about the sensor origin o, then rotated into
  /// the sensor axes:
  ///   w = Σ_links [m (a − g); I α + ω × I ω + (c − o) × m (a − g)]
  ///     − Σ_contacts [f_c; (p_c − o) × f_c].
  Vector6 ftReading(int sensor) const { return ft_sensors_[sensor].reading; }
  /// Bullet's own btMultiBodyJointFeedback of the sensor's fixed link after
  /// the last step, in ftReading's conventions. For diagnosis only: Bullet
  /// 3.24 adds a second articulated-body pass to it that counts the joint
  /// torques and velocity terms again (tests/sandbox/bullet_joint_feedback_test.cpp).
  Vector6 bulletJointFeedback(int sensor) const;

  /// Total normal contact force on a robot link (all objects) and the centre
  /// of pressure of its contact points (world; unchanged when the force is 0).
  double linkCenterOfPressure(int robot_link, Vector3& cop) const;
  /// Contact points (within the processing threshold) that involve the robot.
  int robotContactPoints() const;
  /// Signed distance of a point to a plane object (positive on its normal's side).
  double planeDistance(const Vector3& point, int object) const;

 private:
  void syncKinematics();
  void addJointEndStops();
  template <typename Visit>
  void forEachRobotContact(int robot_link, const btCollisionObject* object, Visit&& visit) const;
  btAlignedObjectArray<btQuaternion> scratch_rotations_;
  btAlignedObjectArray<btVector3> scratch_origins_;
  struct Object {
    SceneObjectSpec spec;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btCollisionObject> body;
    std::unique_ptr<SpringTable> table;
    const btCollisionObject* collider = nullptr;
  };

  const Model& model_;
  SimulationOptions options_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  BulletMultiBody robot_;
  BulletStateMapping mapping_;
  BulletLinkColliders colliders_;
  std::vector<Object> objects_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> end_stops_;
  /// Empty colliders of the end-stopped links that have none (addJointEndStops).
  static constexpr int kAnchorTag = 0x454e44;
  btCompoundShape anchor_shape_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> anchors_;
  static constexpr int kNoLink = -3;
  int external_link_ = kNoLink;
  Vector3 external_force_ = Vector3::Zero(), external_point_ = Vector3::Zero();
  void applyExternalForce();
  struct FtSensorLink {
    std::string joint;
    int link = -1;                 ///< Bullet link of the sensor's child (the sensor frame's link)
    std::vector<int> links;        ///< that link and all its descendants
    std::vector<char> in_subtree;  ///< per Bullet link: one of `links`
    std::unique_ptr<btMultiBodyJointFeedback> feedback;
    Vector6 reading = Vector6::Zero();
    // Scratch of updateFtReadings: the sensor frame's pose, the sub-tree's
    // wrench in world axes about the sensor origin.
    Transform world_M_sensor;
    Vector3 force_world = Vector3::Zero(), moment_world = Vector3::Zero();
  };
  std::vector<FtSensorLink> ft_sensors_;
  /// World angular and COM linear velocities of every Bullet link (index + 1, 0 = base).
  void linkVelocities(std::vector<Vector3>& omega, std::vector<Vector3>& vel);
  void updateFtReadings();
  btAlignedObjectArray<btVector3> local_omega_, local_vel_;  ///< compTreeLinkVelocities' output
  std::vector<Vector3> omega_before_, vel_before_, omega_after_, vel_after_;
  VectorX tau_;
  double time_ = 0.0;
};

}  // namespace hierarch::sandbox
