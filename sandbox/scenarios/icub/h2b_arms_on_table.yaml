# Scenario H2(b) on the real iCub model (issue #6; Nori et al., "iCub whole-body control through
# force regulation on rigid non-coplanar contacts", §4.2-4.4, Figs. 9-10): ../h2b_arms_on_table.yaml
# (humanoid32) with iCubGenova04 from ../shared/models (controller h2b_controller.yaml). iCub
# balancing on both feet (floor, friction 1) puts its forearms on a static table in front of it; the
# same state machine S1 ... S5 adds each arm's force regulation when Bullet reports that forearm on
# the table (Bullet's contact points stand in for iCub's forearm skin), regulating each arm's normal
# force to 15 N while the feet keep the balance: four non-coplanar contacts.
#   S1 stand        feet only, forearms 0.1 rad above level (0.5 s)
#   S2 reach        elbow targets lowered 0.2 rad (to 0.1 rad below level) (1 s cosine ramps; the left arm 0.3 s later)
#   S3 right arm    on the right forearm's contact: enable its point contact, elbow target level, ramp its set-point to 15 N (0.3 s)
#   S4 left arm     the same for the left arm (if it touches first)
#   S5 both arms    both regulated
# iCubGenova04's collision geometry is meshes only, which the sandbox skips: robot_colliders gives
# the robot its only colliders, the sole boxes of the iCub H2a/H3 scenarios and a cylinder per
# forearm along its pronation axis whose bottom line passes through the forearm's contact taxel
# (h2b_controller.yaml: the point contacts are at the skin taxels r_forearm_skin_8 /
# l_forearm_skin_13, not on the pronation axis).
# Set value 15 N per arm, as humanoid32: iCub's forearm and hand (everything beyond the elbow)
# weigh 1.19 kg (11.7 N; humanoid32 1.07 kg), so 15 N is a real push, far above the 1 N contact
# threshold, and 2 x 15 N is 9 % of the robot's 324 N.
# Metrics: com_rms_error, min_cop_margin, max_foot_slip, fell, arm_force_rms_error (Bullet's
# forearm-table normal force - 15 N, from 0.5 s after each arm's first contact), and
# wrench_estimation_rms_error(_per_contact): the four contact forces estimated together from
# iCub's six F/T sensors against Bullet's.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/icub/h2b_arms_on_table.yaml
name: icub_h2b_arms_on_table
controller: h2b_controller.yaml
duration: 20
gravity: true
ee_frame: r_forearm_skin_8
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
  # Table top at z = 0.59792: the height of the right contact taxel with the forearm level (the
  # bottom of its cylinder; the left one is 0.3 mm lower, 0.59762; h2b_controller.yaml). x from
  # 0.11233 to 0.19233: under the forearm cylinders only, from s = -0.03 to s = +0.05 along the
  # pronation axis from the r_forearm frame (the cylinders span s = -0.036 ... 0.107, x = 0.106 ...
  # 0.249; the taxels are at s = 0.0112, x = 0.1536); y +-0.2 covers both forearms.
  - {name: table, type: box, size: [0.08, 0.4, 0.02], pose: [0.15233, 0, 0.58792], friction: 0.8}
robot_colliders:
  # Sole boxes (docs/models.md §3): 0.16 x 0.072 m, centred 26.5 mm ahead of the sole frame and
  # 5 mm outwards, bottom face on the sole frame's plane.
  - {frame: l_sole, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, 0.005, 0.01]}
  - {frame: r_sole, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, -0.005, 0.01]}
  # Forearm cylinders along the wrist pronation axis u (right: (-0.9659, 0, 0.2588) in r_forearm,
  # minus the URDF's r_wrist_prosup axis; left: (0.9659, 0, 0.2588) in l_forearm), from the elbow
  # axis's projection (s = -0.036) to the wrist pitch joint (s = 0.107), as in
  # icub/h4_forearm_press.yaml, but of radius the contact taxel's distance from the axis: 0.04739 m
  # (r_forearm_skin_8) and 0.04773 m (l_forearm_skin_13) instead of iCub's simulator's 0.02, so that
  # the taxel lies on the cylinder's bottom line (the real forearm's underside: iCub's lowest
  # forearm taxels sit 4.7 cm below the pronation axis, the top ones 3.2 cm above it). Attached to
  # the taxel frames (so that the taxel's Bullet link carries the contact for on_contact, the arm
  # forces and the estimation); pose in the taxel frame: the cylinder's centre (s = 0.0355 on the
  # axis) and its z turned onto u.
  - {frame: r_forearm_skin_8, type: cylinder, radius: 0.04739, length: 0.143, pose: [0.02469, 0.00071, -0.04717, -0.0678595, 0.7006487, -0.0684713, 0.706964]}
  - {frame: l_forearm_skin_13, type: cylinder, radius: 0.04773, length: 0.143, pose: [0.02469, -0.00222, -0.04746, -0.7006889, 0.0675298, -0.7069881, 0.068137]}
feet:
  - {frame: l_sole, size: [0.16, 0.072], center: [0.0265, 0.005]}
  - {frame: r_sole, size: [0.16, 0.072], center: [0.0265, -0.005]}
com_task: com
ft_sensors: [l_arm_ft_sensor, r_arm_ft_sensor, l_leg_ft_sensor, r_leg_ft_sensor, l_foot_ft_sensor, r_foot_ft_sensor]
wrench_estimation:
  settle: 0.5
  contacts:
    # The feet at the sole frames themselves (unlike humanoid32, whose foot collider sits above its
    # foot sensor): on iCub l_sole / r_sole hang below l_foot / r_foot, the child of the foot F/T
    # sensors (*_foot_ft_sensor: *_ankle_2 -> *_foot), and the sole boxes are attached there, so
    # each foot contact is alone beyond its foot sensor (and beyond its leg sensor).
    - {frame: l_sole, type: wrench, object: floor}
    - {frame: r_sole, type: wrench, object: floor}
    # The forearms at their contact taxels, beyond the arm sensors (*_arm_ft_sensor: *_shoulder_3 ->
    # *_upper_arm).
    - {frame: r_forearm_skin_8, type: force, object: table}
    - {frame: l_forearm_skin_13, type: force, object: table}
arm_force_regulation:
  - {frame: r_forearm_skin_8, object: table, value: 15, settle: 0.5}
  - {frame: l_forearm_skin_13, object: table, value: 15, settle: 0.5}
# Arm targets [shoulder pitch, roll, yaw, elbow]: elbow level 1.0248542 (h2b_controller.yaml).
states:
  - name: S1_stand
    transitions:
      - {to: S2_reach, after: 0.5}
  - name: S2_reach
    on_enter:
      - {at: 0, set_target: {task: r_arm, value: [-0.5, 0.3, 0.13, 0.9248542], duration: 1}}
      - {at: 0.3, set_target: {task: l_arm, value: [-0.5, 0.3, 0.13, 0.9248542], duration: 1}}
    transitions:
      - {to: S3_right_arm, on_contact: {frame: r_forearm_skin_8, object: table, force_above: 1}}
      - {to: S4_left_arm, on_contact: {frame: l_forearm_skin_13, object: table, force_above: 1}}
  - name: S3_right_arm
    on_enter:
      - {at: 0, enable: {constraint: r_forearm_contact}}
      - {at: 0, set_target: {task: r_arm, value: [-0.5, 0.3, 0.13, 1.0248542]}}
      - {at: 0, set_target: {task: r_arm_force, value: [0, 0, 15], duration: 0.3}}
    transitions:
      - {to: S5_both_arms, on_contact: {frame: l_forearm_skin_13, object: table, force_above: 1}}
  - name: S4_left_arm
    on_enter:
      - {at: 0, enable: {constraint: l_forearm_contact}}
      - {at: 0, set_target: {task: l_arm, value: [-0.5, 0.3, 0.13, 1.0248542]}}
      - {at: 0, set_target: {task: l_arm_force, value: [0, 0, 15], duration: 0.3}}
    transitions:
      - {to: S5_both_arms, on_contact: {frame: r_forearm_skin_8, object: table, force_above: 1}}
  - name: S5_both_arms
    on_enter:
      - {at: 0, enable: {constraint: r_forearm_contact}}
      - {at: 0, enable: {constraint: l_forearm_contact}}
      - {at: 0, set_target: {task: r_arm, value: [-0.5, 0.3, 0.13, 1.0248542]}}
      - {at: 0, set_target: {task: l_arm, value: [-0.5, 0.3, 0.13, 1.0248542]}}
      - {at: 0, set_target: {task: r_arm_force, value: [0, 0, 15], duration: 0.3}}
      - {at: 0, set_target: {task: l_arm_force, value: [0, 0, 15], duration: 0.3}}
