# Controller of the iCub H1 scenario (icub/h1_table_push_*.yaml): the tasks, levels and solver of
# ../h1_controller.yaml (humanoid32; Liu & Padois §4) on the real iCub model iCubGenova04
# (robotology/icub-models), read from ../shared beside the project (never copied into it).
# Quasi-static (Jacobian-transpose) GHC: tau = sum_k P_k J_k^T w_k - J_c^T w_c + g with the root
# in static equilibrium, the sole wrenches in their friction cones with the CoP inside the soles.
# The hand tasks act on iCub's palm frames r_hand_dh_frame / l_hand_dh_frame (the end effector of
# iCub's Cartesian interface, "the centre of the palm"), on the palm face of the palm boxes the
# scenario adds (docs/models.md §3).
robot:
  urdf: ../../../../shared/models/icub_genova04/model.urdf
  base: floating
control_period: 0.001

# Stance (docs/models.md §3): the legs of the H2a/H3 iCub stance (knees bent by 0.4 rad, soles
# flat, base turned by pi about z at the height that puts the soles on z = 0), the arms from an
# inverse kinematics of the palm frames: palm centres at (0.22, +-0.12, 0.52) m, palms facing
# down (right: +z of r_hand_dh_frame points out of the palm, left: -z of l_hand_dh_frame), the
# fingers 28 deg inwards of +x; every arm joint inside its URDF range. The palms start 3 cm above
# the table top (0.49 m).
initial_state:
  base_pose: [0.00056, 0, 0.61094, 0, 0, 1, 0]
  joints: {l_hip_pitch: 0.2, l_knee: -0.4, l_ankle_pitch: -0.2,
           r_hip_pitch: 0.2, r_knee: -0.4, r_ankle_pitch: -0.2,
           r_shoulder_pitch: -0.2630, r_shoulder_roll: 0.5599, r_shoulder_yaw: 1.0831, r_elbow: 0.8096,
           r_wrist_prosup: 0.7011, r_wrist_pitch: -0.7866, r_wrist_yaw: -0.1026,
           l_shoulder_pitch: -0.2630, l_shoulder_roll: 0.5599, l_shoulder_yaw: 1.0831, l_elbow: 0.8096,
           l_wrist_prosup: 0.7011, l_wrist_pitch: -0.7866, l_wrist_yaw: -0.1026}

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
    frame: r_hand_dh_frame
    mode: position
    kp: 1500
    kd: 60
  - name: lh_pos
    type: cartesian
    frame: l_hand_dh_frame
    mode: position
    kp: 1500
    kd: 60
  - name: rh_force
    type: force
    frame: r_hand_dh_frame
    direction: [0, 0, -1]
    target: 30
    kp: 0.02
    kd: 10
    force_ki: 5
    integral_limit: 10
  - name: lh_force
    type: force
    frame: l_hand_dh_frame
    direction: [0, 0, -1]
    target: 30
    kp: 0.02
    kd: 10
    force_ki: 5
    integral_limit: 10
  - name: rh_ori
    type: cartesian
    frame: r_hand_dh_frame
    mode: orientation
    kp: 30
    kd: 0.25
  - name: lh_ori
    type: cartesian
    frame: l_hand_dh_frame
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
  # Moment regularisation per sole (see ../h1_controller.yaml): each sole's moments cost 100 w_r
  # on top of the solver's plain w_r |w|^2.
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
    # own inertia: at 1 kHz the damping of a joint must stay well below 2 M_jj / dt. iCub's diagonal
    # inertias at this stance (crba, docs/models.md §3): wrists M_jj 1.0e-3 (prosup), 1.5e-3
    # (pitch), 1.6e-3 (yaw) kg m^2 -> 2 M_jj / dt 2.1 to 3.2; ankles 4.2e-3 (pitch), 2.2e-3 (roll)
    # -> 8.4, 4.4; neck yaw 6.4e-3 -> 12.9; shoulder yaw 1.2e-2 -> 23.6; hip yaw 1.3e-2 -> 26.8;
    # elbow 1.6e-2 -> 31.4; the rest >= 35.
    kp: {default: 40, l_wrist_prosup: 1, l_wrist_pitch: 2, l_wrist_yaw: 2, r_wrist_prosup: 1, r_wrist_pitch: 2,
         r_wrist_yaw: 2, neck_yaw: 2, l_hip_yaw: 10, r_hip_yaw: 10, l_ankle_pitch: 20, l_ankle_roll: 20,
         r_ankle_pitch: 20, r_ankle_roll: 20}
    kd: {default: 2, l_wrist_prosup: 0.05, l_wrist_pitch: 0.1, l_wrist_yaw: 0.1, r_wrist_prosup: 0.05,
         r_wrist_pitch: 0.1, r_wrist_yaw: 0.1, neck_yaw: 0.1, l_hip_yaw: 0.5, r_hip_yaw: 0.5, l_ankle_pitch: 0.5,
         l_ankle_roll: 0.5, r_ankle_pitch: 0.5, r_ankle_roll: 0.5, l_elbow: 0.5, r_elbow: 0.5,
         l_shoulder_yaw: 0.5, r_shoulder_yaw: 0.5}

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
  # The sole boxes' bottom faces (0.16 x 0.072 m, centred 26.5 mm ahead of the sole frames and
  # 5 mm outwards; docs/models.md §3), as in the iCub H3 min-torque controllers.
  - name: left_cop
    type: cop
    contact: left_foot
    x: [-0.0535, 0.1065]
    y: [-0.031, 0.041]
  - name: right_cop
    type: cop
    contact: right_foot
    x: [-0.0535, 0.1065]
    y: [-0.041, 0.031]
  - name: torques
    type: torque-limits

levels: [[com], [rh_pos, lh_pos], [rh_force, lh_force], [rh_ori, lh_ori, head], [posture, lf_wrench, rf_wrench]]
solver:
  type: ghc-quasistatic
  ghc-quasistatic:
    regularization: 1.0e-6
