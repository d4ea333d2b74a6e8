# Controller of scenario H2(b) (h2b_arms_on_table.yaml; issue #6, Nori et al. §4.2-4.4, the
# experiment on four non-coplanar contacts): humanoid32 free floating on both feet, knees bent
# (hip 0.3, knee -0.6, ankle -0.3: straight knees are a singularity of the feet's closed chains,
# docs/solvers.md), the arms held forward (shoulder pitch -0.5, elbow 1.1708: each forearm 0.1 rad above
# level, 1 cm over a table).
# Solver tsid with force_distribution momentum (f0 = 0, as H2a): the wrenches of every ENABLED
# contact solve  A f = Hdot* - [m g; 0]  (Hdot* from the CoM task and the angular momentum) with
# the least W-norm, and every wrench task on an enabled contact is a set-point of that
# distribution (the paper's extra constraints w_ra = w_d, w_la = w_d of eq. 16). The forearm
# contacts (point contacts at r_forearm_bottom / l_forearm_bottom, the cylinders' bottom under the
# mid-forearm frames: a point on the pronation axis would leave the forearm's roll free in the
# controller while the table's friction holds it in Bullet) start disabled (wrench pinned to 0); the
# scenario's state machine enables each one when Bullet reports the forearm on the table, and
# ramps its set-point (world axes: [0, 0, f_d], the table pushing the forearm up) to 15 N.
robot:
  urdf: ../models/humanoid32.urdf
  base: floating
control_period: 0.001

initial_state:
  # Soles flat on the ground plane z = 0 at x = 0.02 (as with straight legs): the knee bend lowers
  # and moves the pelvis by (-0.009752, 0, -0.019429) m.
  base_pose: [-0.009752, 0, 0.600571, 0, 0, 0, 1]
  joints: {l_hip_pitch: 0.3, l_knee: -0.6, l_ankle_pitch: -0.3, r_hip_pitch: 0.3, r_knee: -0.6, r_ankle_pitch: -0.3,
           r_shoulder_pitch: -0.5, r_elbow: 1.1707963267948966,
           l_shoulder_pitch: -0.5, l_elbow: 1.1707963267948966}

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
  - name: r_arm                # the reaching motion (shoulder roll and yaw held at 0)
    type: posture
    joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]
    target: [-0.5, 0, 0, 1.1707963267948966]
    kp: 100
    kd: 20
  - name: l_arm
    type: posture
    joints: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow]
    target: [-0.5, 0, 0, 1.1707963267948966]
    kp: 100
    kd: 20
  - name: posture              # the initial configuration of every joint but the arm tasks' (a
    type: posture              # target that contradicted them would drift in their null space)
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
  - name: r_forearm_contact    # enabled by the scenario on contact with the table
    type: contact
    frame: r_forearm_bottom
    contact_type: point
    enabled: false
    kd: 20                     # damps the forearm's residual velocity at the contact
  - name: l_forearm_contact
    type: contact
    frame: l_forearm_bottom
    contact_type: point
    enabled: false
    kd: 20

levels: [[r_arm_force, l_arm_force, com], [r_arm, l_arm], [posture]]
solver:
  type: tsid
  tsid:
    rank_tolerance: 1.0e-6
    force_distribution: momentum
    # Hdot*_angular = -K_w L - K_i int L dt. Damping alone (K_w 2, K_i 0, the paper's law) leaves the
    # zero dynamics unstable: the posture, lowest, cannot hold the robot's mean orientation, which
    # only the contact moments can change, and the run diverges at 10.3 s. The integral of L
    # (Nava et al. 2016) closes that loop; docs/results.md H2(b).
    angular_momentum_gain: 10
    angular_momentum_integral_gain: 3
    moment_weight: 1.0e4
