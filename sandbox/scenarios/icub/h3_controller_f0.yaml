# Controller of icub/h3_min_torque_f0.yaml: the tasks, stance, contacts and
# gains of icub/h2a_controller.yaml (iCubGenova04), f0 = 0: the W-weighted
# least-norm wrenches (moment_weight 1e4), as ../h3_controller_f0.yaml.
robot:
  urdf: ../../../../shared/models/icub_genova04/model.urdf
  base: floating
control_period: 0.001

# Stance (docs/models.md, "iCubGenova04 in the sandbox"): knees bent by
# 0.4 rad (hip pitch 0.2, knee -0.4, ankle pitch -0.2: soles flat, trunk
# upright), arms slightly forward and out (shoulder pitch -0.3, roll 0.3,
# elbow 0.5, inside iCub's elbow range [0.26, 1.85]). iCub's root frame has
# x backward, so the base is turned by pi about z (quaternion [0 0 1 0]) to
# face +x. From the model's forward kinematics in this stance the soles are
# 0.61094 m below the root and 0.56 mm ahead of it (robot's x): the base at
# (0.00056, 0, 0.61094) puts both soles on z = 0, their midpoint at the
# origin. The CoM is 7 mm ahead of the sole frames (19.5 mm behind the
# centres of the sole boxes).
initial_state:
  base_pose: [0.00056, 0, 0.61094, 0, 0, 1, 0]
  joints: {l_hip_pitch: 0.2, l_knee: -0.4, l_ankle_pitch: -0.2,
           r_hip_pitch: 0.2, r_knee: -0.4, r_ankle_pitch: -0.2,
           l_shoulder_pitch: -0.3, l_shoulder_roll: 0.3, l_elbow: 0.5,
           r_shoulder_pitch: -0.3, r_shoulder_roll: 0.3, r_elbow: 0.5}

tasks:
  - name: com
    type: com                  # 3-D, target: the initial CoM (hold)
    kp: 40
    kd: 13
  - name: posture
    type: posture
    target: hold               # the initial stance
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

levels: [[com], [posture]]
solver:
  type: tsid
  tsid:
    force_distribution: momentum
    angular_momentum_gain: 2.0
    moment_weight: 1.0e4
