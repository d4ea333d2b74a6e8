# KUKA LWR4 reaching: end effector above elbow above posture (the task set of
# the GHC paper's experiments), with the equation of motion and joint limits.
# Run:  build/bin/hierarch solve sandbox/configs/kuka_lwr4.yaml [--solver hqp]
robot:
  urdf: ../models/kuka_lwr4.urdf   # relative to this file
  base: fixed
control_period: 0.001

initial_state:
  joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}

tasks:
  - name: end_effector
    type: cartesian
    frame: lwr_ee
    mode: position
    target: [0.45, 0.15, 0.55]
    kp: 30
    kd: 20
    weight: 1.0
  - name: elbow
    type: cartesian
    frame: lwr_elbow
    mode: position
    target: [0.0, 0.0, 0.65]
    kp: 30
    kd: 20
    weight: 0.01
  - name: posture
    type: posture            # all seven joints, target: the neutral configuration
    kp: 30
    kd: 20
    weight: 0.0001

constraints:
  - name: dynamics
    type: equation-of-motion
  - name: joint_positions
    type: joint-position-limits
  - name: joint_velocities
    type: joint-velocity-limits
  - name: torques
    type: torque-limits
  - name: obstacle
    type: obstacle-plane        # keep the end effector above z = 0.2 m
    frame: lwr_ee
    normal: [0, 0, 1]
    offset: 0.2
    min_distance: 0.02
    influence_distance: 0.15
    gain: 0.5

levels: [[end_effector], [elbow], [posture]]   # used by hqp and ghc; weighted uses the weights
solver:
  type: weighted
  weighted:
    regularization: 1.0e-6

qp:
  type: active-set
  max_iterations: 500
