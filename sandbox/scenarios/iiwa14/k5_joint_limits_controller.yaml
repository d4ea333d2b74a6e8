# Controller of scenario K5 (k5_lemniscate_joint_limits.yaml): the KUKA iiwa14
# (../shared/models/kuka_iiwa14, read from beside the project, never copied
# into it) tracking a lemniscate that asks its elbow (iiwa_joint_4, range
# ±2.094 rad) to bend past its limit, under hard joint position limits with
# the 0.05 rad margin of docs/constraints.md, the URDF's velocity limits and
# efforts, and gravity.
robot:
  urdf: ../../../../shared/models/kuka_iiwa14/model.urdf
  base: fixed
control_period: 0.001

initial_state:
  joints: {iiwa_joint_2: 0.5, iiwa_joint_4: -1.6, iiwa_joint_6: 0.6}

tasks:
  - name: end_effector
    type: cartesian
    frame: iiwa_link_ee
    mode: position
    target: [0.2, 0.0, 0.55]     # the lemniscate's centre; the trajectory event drives it
    kp: 100
    kd: 20
  - name: posture
    type: posture                # all seven joints, target: the initial configuration
    target: hold
    kp: 30
    kd: 20
    weight: 1.0e-3

constraints:
  - name: dynamics
    type: equation-of-motion
  - name: joint_limits
    type: joint-position-limits  # formulation: viable (the default); the one-period bound fails here
    margin: 0.05
  - name: joint_velocities
    type: joint-velocity-limits
  - name: torques
    type: torque-limits

levels: [[end_effector], [posture]]
solver:
  type: ghc
  ghc:
    regularization: 0.01
