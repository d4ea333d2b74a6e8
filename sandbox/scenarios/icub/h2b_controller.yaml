# Controller of the iCub H2(b) scenario (icub/h2b_arms_on_table.yaml; issue #6, Nori et al.
# §4.2-4.4, four non-coplanar contacts): the tasks, levels, gains and solver of
# ../h2b_controller.yaml (humanoid32) on the real iCub model iCubGenova04 (robotology/icub-models,
# 33.06 kg), read from ../shared beside the project (never copied into it). Free floating on both
# feet at the model's own l_sole / r_sole frames (as icub/h2a_controller.yaml); the forearms as
# point contacts at two of iCub's forearm skin taxels (below), disabled until the scenario's state
# machine sees the forearm on the table.
# Solver tsid with force_distribution momentum: the wrenches of every ENABLED contact solve
# A f = Hdot* - [m g; 0] with the least W-norm, and the world-axes wrench tasks r_arm_force /
# l_arm_force on the forearm contacts are set-points of that distribution (the paper's w_ra = w_d,
# w_la = w_d, eq. 16), ramped by the scenario to [0, 0, 15] N.
robot:
  urdf: ../../../../shared/models/icub_genova04/model.urdf
  base: floating
control_period: 0.001

# Stance: the legs and base of the iCub H2a/H3 scenarios (knees bent by 0.4 rad: hip pitch 0.2,
# knee -0.4, ankle pitch -0.2; soles flat on z = 0, their midpoint at the origin; base turned by pi
# about z, iCub's root x points backward; docs/models.md §3). Bent knees are required here (see
# ../h2b_controller.yaml: straight knees are a singularity when the wrenches are fixed first).
# Arms forward (forward kinematics of the URDF at this stance, a script outside the repository):
#   shoulder pitch -0.5 (upper arm 0.5 rad forward), shoulder roll 0.3 (the roll of the H2a stance:
#   the upper arm clear of the torso), shoulder yaw 0.13 (turns the forearm back parallel to x: the
#   roll alone points it 6.5 deg outwards; with 0.13 its axis is (1, -0.002, 0) in the world),
#   elbow 1.0248542 LEVEL: the pronation axis horizontal, r_forearm / l_forearm at
#   (0.14233, -/+0.13744, 0.64531) m, the contact taxels at (0.15357, -0.13686, 0.59792) and
#   (0.15357, 0.13539, 0.59762): the bottom of the scenario's forearm cylinders, the table top.
# The elbows start 0.1 rad above level (1.1248542): the forearms point 0.1 rad up about the elbow
# axis, the taxels 4.9 mm above their level height.
# The CoM is then 12.2 mm ahead of the sole frames (the arms forward: +5 mm from H2a's stance).
initial_state:
  base_pose: [0.00056, 0, 0.61094, 0, 0, 1, 0]
  joints: {l_hip_pitch: 0.2, l_knee: -0.4, l_ankle_pitch: -0.2,
           r_hip_pitch: 0.2, r_knee: -0.4, r_ankle_pitch: -0.2,
           r_shoulder_pitch: -0.5, r_shoulder_roll: 0.3, r_shoulder_yaw: 0.13, r_elbow: 1.1248542,
           l_shoulder_pitch: -0.5, l_shoulder_roll: 0.3, l_shoulder_yaw: 0.13, l_elbow: 1.1248542}

tasks:
  - name: r_arm_force          # set-point of the right forearm's force (world axes), N
    type: wrench
    contact: r_forearm_contact
    axes: world
    target: [0, 0, 0]
  - name: l_arm_force
    type: wrench
    contact: l_forearm_contact
    axes: world
    target: [0, 0, 0]
  - name: com
    type: com                  # 3-D, target: the initial CoM (hold)
    kp: 40
    kd: 13
  - name: r_arm                # the reaching motion (shoulder roll and yaw held)
    type: posture
    joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]
    target: [-0.5, 0.3, 0.13, 1.1248542]
    kp: 100
    kd: 20
  - name: l_arm
    type: posture
    joints: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow]
    target: [-0.5, 0.3, 0.13, 1.1248542]
    kp: 100
    kd: 20
  - name: posture              # the initial configuration of every joint but the arm tasks'
    type: posture
    joints: [torso_pitch, torso_roll, torso_yaw, neck_pitch, neck_roll, neck_yaw,
             l_wrist_prosup, l_wrist_pitch, l_wrist_yaw, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw,
             l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll,
             r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]
    target: hold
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
  # The forearm contacts are at the skin taxels r_forearm_skin_8 and l_forearm_skin_13 (frames of
  # the URDF on r_forearm / l_forearm): in this arm pose the lowest taxel of each forearm, its
  # normal straight down (to 0.6 deg), 11.2 mm ahead of the r_forearm / l_forearm frame along the
  # pronation axis and 47.4 / 47.7 mm below it; the scenario's forearm cylinders pass through them.
  # NOT at r_forearm itself (humanoid32 and icub/h4 use that frame): r_forearm lies ON the
  # pronation axis, and iCub's forearm link (the one that touches the table) is the child of
  # *_wrist_prosup, so a point contact there leaves the pronation free in the controller's model
  # while the table's friction on the forearm's surface blocks it in Bullet. Measured (20 s, a
  # 0.02 m cylinder along the axis, contact at r_forearm): the controller commands pronation and
  # wrist accelerations Bullet never realises (-12.9 rad/s^2 commanded, ~0 realised), the forearms
  # roll 1.4 cm inwards on the table, both wrist_prosup joints reach 0.85 rad and the posture error
  # grows to 1.57 rad (with K_I 10: 1.63). A contact point on the surface makes the pronation move
  # the contact, as it does in Bullet.
  - name: r_forearm_contact    # enabled by the scenario on contact with the table
    type: contact
    frame: r_forearm_skin_8
    contact_type: point
    enabled: false
    kd: 20                     # damps the forearm's residual velocity at the contact
  - name: l_forearm_contact
    type: contact
    frame: l_forearm_skin_13
    contact_type: point
    enabled: false
    kd: 20

levels: [[r_arm_force, l_arm_force, com], [r_arm, l_arm], [posture]]
solver:
  type: tsid
  tsid:
    rank_tolerance: 1.0e-6
    force_distribution: momentum
    # Hdot*_angular = -K_w L - K_i int L dt: the integral of the angular momentum against the
    # unstable zero dynamics of damping alone (docs/solvers.md, "Zero dynamics"). K_w 10 as
    # humanoid32; K_I 6 instead of its 3. Measured over 20 s with K_w 10 (posture error at 5 / 10 /
    # 20 s): K_I 3: 0.31 / 0.42 / 0.51 rad, still growing (the neck pitch drifts to 0.34 rad);
    # K_I 4, 6, 8, 10, 15: flat at 0.32, 0.26, 0.28, 0.24, 0.23 from 5 s on; K_I 20: 0.34 / 0.52 /
    # 0.83, growing. K_w 5 with K_I 6 grows (0.41 / 0.59 / 0.91); K_w 20 with K_I 6 is flat (0.26).
    angular_momentum_gain: 10
    angular_momentum_integral_gain: 6
    moment_weight: 1.0e4
