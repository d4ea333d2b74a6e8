# Controller of scenario K3-lemniscate (k3_lemniscate.yaml): k3_controller.yaml
# with the end-effector gains of a tracked trajectory (kp 100, kd 20, GHC paper §V).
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
    target: [-0.6, 0.25, 0.3]    # the lemniscate's centre; the trajectory event drives it
    kp: 100                      # GHC paper §V: kp 100, kd 20 when tracking a trajectory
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

levels: [[posture], [elbow], [end_effector]]
solver:
  type: ghc
  ghc:
    regularization: 0.01
