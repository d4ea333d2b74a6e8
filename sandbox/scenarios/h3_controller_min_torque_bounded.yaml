# Controller of scenario h3_min_torque_min_torque_bounded.yaml: the tasks,
# contacts and wrench points of h2a_controller.yaml (see there), in the stance
# below, with the min-torque distribution under friction pyramids (mu 1), the
# CoP inside the soles and Arslan's strict |M_x| <= 4 N m per foot.
robot:
  urdf: ../models/humanoid32.urdf
  base: floating
control_period: 0.001

# Stance: a 0.065 rad (3.7 deg) forward lean at the ankles, the rest of the
# body as at q = 0. At q = 0 the CoM is 3.1 cm behind the sole centres (4 cm
# from the heels): every distribution then needs a total pitch moment of
# m g 0.031 = 9 N m at the centres, and f0 = 0 splits it equally between the
# feet, so the unloaded foot's CoP reached its heel (its load below 65 N, at a
# CoM 3.7 cm to the side) and the foot tipped (docs/results.md, H3). With this
# lean the CoM is above the sole centres (CoPs at rest within 0.2 mm of them).
# Root pitched by the same angle about the ankle axes (0, +-0.07, 0.065), soles
# flat on z = 0 at x = 0.02 as in the upright stance.
initial_state:
  base_pose: [0.0360496, 0, 0.6188280, 0, 0.0324943, 0, 0.9994719]
  # Arms off their URDF lower limits (shoulder roll and elbow have lower = 0,
  # the neutral pose sits on them): with Bullet's end stops on, the CoM
  # task's arm swing (0.34 to 0.94 rad of shoulder roll) stays clear of them.
  joints: {l_ankle_pitch: -0.065, r_ankle_pitch: -0.065, l_shoulder_roll: 0.4, r_shoulder_roll: 0.4, l_elbow: 0.3, r_elbow: 0.3}

tasks:
  - name: com
    type: com                  # 3-D, target: the initial CoM (hold)
    kp: 40
    kd: 13
  - name: posture
    type: posture              # target: the initial stance (model joint order)
    target: [0, 0, 0, 0, -0.065, 0,   0, 0, 0, 0, -0.065, 0,   0, 0, 0,
             0, 0.4, 0, 0.3, 0, 0, 0,   0, 0, 0,   0, 0.4, 0, 0.3, 0, 0, 0]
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
    force_distribution: min-torque
    friction: 1.0
    max_moment_x: 4.0
    contacts:
      left_foot: {cop_x: [-0.07, 0.07], cop_y: [-0.03, 0.03]}
      right_foot: {cop_x: [-0.07, 0.07], cop_y: [-0.03, 0.03]}
    angular_momentum_gain: 2.0
    moment_weight: 1.0e4
