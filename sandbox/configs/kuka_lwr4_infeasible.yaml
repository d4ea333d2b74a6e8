# An infeasible control instant, to see how the Controller names its cause and
# recovers (docs/config.md, "Command and failure"): the KUKA arm moving at
# 0.01 rad/s in every joint against a 1e-4 rad/s velocity limit that may brake
# at most 5 rad/s^2, with 1 mN m of torque: no command satisfies every row.
#   build/bin/hierarch solve sandbox/configs/kuka_lwr4_infeasible.yaml [--json]
# The default fallback (relax) solves the step with the hard rows widened by
# the least amount; `fallback: {type: damped-gravity}` commands damped gravity
# compensation within the torque bounds instead.
robot:
  urdf: ../models/kuka_lwr4.urdf
  base: fixed
control_period: 0.001

initial_state:
  joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}
  v: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01]

tasks:
  - {name: end_effector, type: cartesian, frame: lwr_ee, target: [0.45, 0.15, 0.55], kp: 100, kd: 20}
  - {name: posture, type: posture, kp: 30, kd: 20}

constraints:
  - {name: dynamics, type: equation-of-motion}
  - {name: velocities, type: joint-velocity-limits, limit: 1.0e-4, braking_acceleration: 5}
  - {name: torques, type: torque-limits, limit: 1.0e-3}

levels: [[end_effector], [posture]]
solver: {type: hqp}
fallback: {type: relax, damping: 1.0}
