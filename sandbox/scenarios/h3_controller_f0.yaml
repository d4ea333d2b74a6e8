# Controller of scenario h3_min_torque_f0.yaml: h2a_controller.yaml with this
# force distribution (see there for the tasks and the wrenches' points).
robot:
  urdf: ../models/humanoid32.urdf
  base: floating
control_period: 0.001

initial_state:
  base_pose: [0, 0, 0.62, 0, 0, 0, 1]     # soles on the ground plane z = 0

tasks:
  - name: com
    type: com                  # 3-D, target: the initial CoM (hold)
    kp: 40
    kd: 13
  - name: posture
    type: posture              # the initial (zero) configuration
    kp: 20
    kd: 9

constraints:
  - name: dynamics
    type: equation-of-motion
  - name: left_foot
    type: contact
    frame: l_sole
    contact_type: planar
  - name: right_foot
    type: contact
    frame: r_sole
    contact_type: planar

solver:
  type: tsid
  levels: [[com], [posture]]
  force_distribution: momentum
  angular_momentum_gain: 2.0
  moment_weight: 1.0e4
