# Controller of scenario H1 under the DYNAMIC GHC (h1_table_push_ghc_*.yaml; issue #6, Liu & Padois
# §4 with the acceleration-level GHC of Liu, Tan & Padois): humanoid32 standing on both feet in front
# of the table on a spring, the hands pushing on it in turn with 30 N. The same tasks as
# h1_controller.yaml (the quasi-static variant) with acceleration gains (1/s^2, 1/s), and the force
# made as an acceleration-level controller can make it: each hand is a point contact, switched on
# by the scenario when Bullet reports the palm on the table, whose wrench has a set-point task
# (rh_push / lh_push, world axes [0, 0, f]: the table pushes the hand up); on contact the hand's
# position task is deleted (alpha_ii -> 1 over the rearrangement period) and the set-point ramped to
# 30 N, on release the reverse. An admittance force task (type force) cannot press in closed loop:
# commanding an acceleration into a table only yields m_eff * a of force (docs/results.md, H1).
# wrench_regularization 1e-12: with the acceleration regularisation's 1e-6 on the contact wrenches
# too, the QP prefers letting the robot fall (smaller normal forces) through the tasks' cheap
# free directions (docs/solvers.md, ghc).
robot:
  urdf: ../models/humanoid32.urdf
  base: floating
control_period: 0.001

initial_state:
  base_pose: [0, 0, 0.62, 0, 0, 0, 1]     # soles on the ground plane z = 0
  joints:
    # Hands in front of the chest, palms (the hand boxes' -x faces) facing down, 3 cm above the table.
    r_shoulder_pitch: -0.3
    r_elbow: 1.0
    r_wrist_yaw: -0.2707963267948966
    l_shoulder_pitch: -0.3
    l_elbow: 1.0
    l_wrist_yaw: -0.2707963267948966

tasks:
  - name: com
    type: com
    horizontal: true
    kp: 40
    kd: 13
  - name: rh_pos
    type: cartesian
    frame: r_hand
    mode: position
    kp: 100
    kd: 20
  - name: lh_pos
    type: cartesian
    frame: l_hand
    mode: position
    kp: 100
    kd: 20
  # Hand force set-points (N, world axes), weighted objectives of the wrench block (no projector).
  - {name: rh_push, type: wrench, contact: rh_contact, axes: world, target: [0, 0, 0]}
  - {name: lh_push, type: wrench, contact: lh_contact, axes: world, target: [0, 0, 0]}
  - name: rh_ori
    type: cartesian
    frame: r_hand
    mode: orientation
    kp: 100
    kd: 20
  - name: lh_ori
    type: cartesian
    frame: l_hand
    mode: orientation
    kp: 100
    kd: 20
  - name: head
    type: cartesian
    frame: head
    mode: orientation
    selection: [0, 1, 0]
    kp: 100
    kd: 20
  - name: posture
    type: posture
    target: hold               # the initial configuration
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
  - name: left_friction
    type: friction-cone
    contact: left_foot
    mu: 0.6
    facets: 4
  - name: right_friction
    type: friction-cone
    contact: right_foot
    mu: 0.6
    facets: 4
  - name: left_cop
    type: cop
    contact: left_foot
    x: [-0.06, 0.06]
    y: [-0.025, 0.025]
  - name: right_cop
    type: cop
    contact: right_foot
    x: [-0.06, 0.06]
    y: [-0.025, 0.025]
  - name: torques
    type: torque-limits
  # The palms on the table (enabled by the scenario on contact); kd damps the hand's velocity there.
  - {name: rh_contact, type: contact, frame: r_hand, contact_type: point, enabled: false, kd: 20}
  - {name: lh_contact, type: contact, frame: l_hand, contact_type: point, enabled: false, kd: 20}

levels: [[com], [rh_pos, lh_pos, rh_push, lh_push], [rh_ori, lh_ori, head], [posture]]
solver:
  type: ghc
  ghc:
    regularization: 1.0e-6
    wrench_regularization: 1.0e-12
