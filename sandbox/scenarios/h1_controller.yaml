# Controller of scenario H1 (h1_table_push_*.yaml; Liu & Padois, "Whole-body hierarchical motion
# and force control for humanoid robots", §4): humanoid32 standing on both feet in front of a table
# on a spring, the hands reaching it and pushing on it in turn with 30 N.
# Solver: the quasi-static (Jacobian-transpose) GHC, tau = sum_k P_k J_k^T w_k - J_c^T w_c + g with
# the root in static equilibrium, the feet's wrenches in their friction cones with the CoP inside the
# sole. Task gains are virtual spring-dampers (N/m, N s/m; N m/rad for the posture); the force
# tasks push along -z with F_ref + force_ki int(F_ref - F) (the measured hand-table force is fed by
# the scenario's force_tasks).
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
    kp: 2000
    kd: 200
    ki: 4000                   # the posture (projected in the Euclidean, not the inertial, metric) pulls on it
    integral_limit: 0.02
  - name: rh_pos
    type: cartesian
    frame: r_hand
    mode: position
    kp: 1500
    kd: 60
  - name: lh_pos
    type: cartesian
    frame: l_hand
    mode: position
    kp: 1500
    kd: 60
  - name: rh_force
    type: force
    frame: r_hand
    direction: [0, 0, -1]
    target: 30
    kp: 0.02
    kd: 10
    force_ki: 5
    integral_limit: 10
  - name: lh_force
    type: force
    frame: l_hand
    direction: [0, 0, -1]
    target: 30
    kp: 0.02
    kd: 10
    force_ki: 5
    integral_limit: 10
  - name: rh_ori
    type: cartesian
    frame: r_hand
    mode: orientation
    kp: 30
    kd: 0.25
  - name: lh_ori
    type: cartesian
    frame: l_hand
    mode: orientation
    kp: 30
    kd: 0.25
  - name: head
    type: cartesian
    frame: head
    mode: orientation
    selection: [0, 1, 0]
    kp: 10
    kd: 1
  # Contact-force regularisation per foot. The paper regularises the 3-D forces of each sole corner,
  # w_r sum |f_corner|^2: for a sole of half-sizes a, b that costs the moments 1/(4 a^2), 1/(4 b^2)
  # (50 to 280) times more than the forces. With the solver's plain w_r |w|^2 (1e-6) the moments are
  # as cheap as the forces, and the 30 N push puts both CoPs on the soles' borders (measured: the
  # left CoP on its edge, then the feet tip). Here each sole's moments cost 100 w_r on top.
  - name: lf_wrench
    type: wrench
    contact: left_foot
    selection: [0, 0, 0, 1, 1, 1]
    weight: 1.0e-4
  - name: rf_wrench
    type: wrench
    contact: right_foot
    selection: [0, 0, 0, 1, 1, 1]
    weight: 1.0e-4
  - name: posture
    type: posture
    target: hold               # the initial configuration
    # Joint stiffness (N m/rad) and damping (N m s/rad). A Jacobian-transpose law sees each joint's
    # own inertia: at 1 kHz the damping of a joint must stay well below 2 M_jj / dt (wrists: M_jj
    # 4e-4 to 1.3e-3 kg m^2 -> Kd < 0.8), hence the light wrist and neck gains.
    kp: {default: 40, l_wrist_prosup: 1, l_wrist_pitch: 2, l_wrist_yaw: 2, r_wrist_prosup: 1, r_wrist_pitch: 2,
         r_wrist_yaw: 2, neck_yaw: 2, l_hip_yaw: 10, r_hip_yaw: 10, l_ankle_pitch: 20, l_ankle_roll: 20,
         r_ankle_pitch: 20, r_ankle_roll: 20}
    kd: {default: 2, l_wrist_prosup: 0.05, l_wrist_pitch: 0.1, l_wrist_yaw: 0.1, r_wrist_prosup: 0.05,
         r_wrist_pitch: 0.1, r_wrist_yaw: 0.1, neck_yaw: 0.1, l_hip_yaw: 0.5, r_hip_yaw: 0.5, l_ankle_pitch: 0.5,
         l_ankle_roll: 0.5, r_ankle_pitch: 0.5, r_ankle_roll: 0.5, l_elbow: 0.5, r_elbow: 0.5}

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

levels: [[com], [rh_pos, lh_pos], [rh_force, lh_force], [rh_ori, lh_ori, head], [posture, lf_wrench, rf_wrench]]
solver:
  type: ghc-quasistatic
  ghc-quasistatic:
    regularization: 1.0e-6
