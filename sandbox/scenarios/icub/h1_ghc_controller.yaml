# Controller of scenario H1 on the real iCub under the DYNAMIC GHC (h1_table_push_ghc_*.yaml;
# issue #6): iCubGenova04 (from ../shared/models) with the tasks, frames and constraints of
# icub/h1_controller.yaml and the dynamic-GHC changes of ../h1_ghc_controller.yaml: acceleration
# gains (CoM 40/13, hands and orientations 100/20, head 100/20, posture 20/9), each palm
# (r_hand_dh_frame / l_hand_dh_frame) a point contact switched on by the scenario with a world-axes
# wrench set-point (rh_push / lh_push), no sole-moment wrench tasks, and the contact wrenches
# regularised at 1e-12 (docs/solvers.md, ghc). Numbers: docs/results.md (H1, iCub).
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
    kp: 40
    kd: 13
  - name: rh_pos
    type: cartesian
    frame: r_hand_dh_frame
    mode: position
    kp: 100
    kd: 20
  - name: lh_pos
    type: cartesian
    frame: l_hand_dh_frame
    mode: position
    kp: 100
    kd: 20
  # Hand force set-points (N, world axes: the table pushes the palm up), weighted wrench objectives.
  - {name: rh_push, type: wrench, contact: rh_contact, axes: world, target: [0, 0, 0]}
  - {name: lh_push, type: wrench, contact: lh_contact, axes: world, target: [0, 0, 0]}
  - name: rh_ori
    type: cartesian
    frame: r_hand_dh_frame
    mode: orientation
    kp: 100
    kd: 20
  - name: lh_ori
    type: cartesian
    frame: l_hand_dh_frame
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
  # The palms on the table (enabled by the scenario on contact); kd damps the hand's velocity there.
  - {name: rh_contact, type: contact, frame: r_hand_dh_frame, contact_type: point, enabled: false, kd: 20}
  - {name: lh_contact, type: contact, frame: l_hand_dh_frame, contact_type: point, enabled: false, kd: 20}

levels: [[com], [rh_pos, lh_pos, rh_push, lh_push], [rh_ori, lh_ori, head], [posture]]
solver:
  type: ghc
  ghc:
    regularization: 1.0e-6
    wrench_regularization: 1.0e-12
