# Controller of the weighted runs of K4 (k4_weighted_ratio_*.yaml): k3_controller.yaml
# under the weighted solver (one QP, sum w_i |A_i x - b_i|^2 + 1e-6 |x|^2); the
# weights are set by the scenario's hierarchy events.
robot:
  urdf: ../models/kuka_lwr4.urdf
  base: fixed
control_period: 0.001

initial_state:
  joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}

tasks:
  - name: end_effector
    type: cartesian
    frame: lwr_ee
    mode: position
    target: [-0.6, 0.25, 0.3]    # reachable (0.65 m from the shoulder), 0.65 m from the elbow target: incompatible
    kp: 30
    kd: 20
  - name: elbow
    type: cartesian
    frame: lwr_elbow
    mode: position
    # On the elbow's reachable sphere: the elbow is 0.4 m from the shoulder
    # (joint 2 at z = 0.31), |(-0.12, 0.05, 0.378286)| = 0.4000004.
    # (The former (0, 0, 0.65) is 0.34 m from the shoulder: unreachable, 0.06 m error.)
    target: [-0.12, 0.05, 0.688286]
    kp: 30
    kd: 20
  - name: posture
    type: posture                # all seven joints, target: the initial configuration
    target: [0, 0.6, 0, -1.2, 0, 0.5, 0]
    kp: 30
    kd: 20

constraints:
  - name: dynamics
    type: equation-of-motion
  # No joint-position-limits: its one-period bound needs decelerations that
  # |tau| <= 2 N m cannot give (the problem turns infeasible near a limit).
  - name: joint_velocities
    type: joint-velocity-limits
    limit: 1.0
  - name: torques
    type: torque-limits
    limit: 2.0

levels: [[posture], [elbow], [end_effector]]   # ignored by the weighted solver
solver:
  type: weighted
  weighted:
    regularization: 1.0e-6        # 0.01 would swamp tasks of weight 1e-3 .. 1e-6
