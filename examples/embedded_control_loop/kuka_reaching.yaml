# The controller of examples/embedded_control_loop: the KUKA LWR4 with an
# end-effector position task, an elbow task and a posture task, GHC.
robot:
  urdf: ../../sandbox/models/kuka_lwr4.urdf   # relative to this file
  base: fixed
control_period: 0.001
initial_state:
  joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}

tasks:
  - {name: end_effector, type: cartesian, frame: lwr_ee, mode: position, target: [0.35, 0.2, 0.6], kp: 30, kd: 20}
  - {name: elbow, type: cartesian, frame: lwr_elbow, mode: position, target: [-0.12, 0.05, 0.688286], kp: 30, kd: 20}
  - {name: posture, type: posture, target: [0, 0.6, 0, -1.2, 0, 0.5, 0], kp: 30, kd: 20}

constraints:
  - {name: dynamics, type: equation-of-motion}
  - {name: joint_velocities, type: joint-velocity-limits, limit: 1.5}
  - {name: torques, type: torque-limits}

levels: [[elbow], [end_effector], [posture]]   # the same stack under every solver
solver:
  type: ghc
  ghc: {regularization: 1.0e-6}
  hqp: {rank_tolerance: 1.0e-7}
