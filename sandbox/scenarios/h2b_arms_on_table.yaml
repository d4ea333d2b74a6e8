# Scenario H2(b) (issue #6; Nori et al., "iCub whole-body control through force regulation on
# rigid non-coplanar contacts", §4.2-4.4, Figs. 9-10): humanoid32 balancing on both feet (floor,
# friction 1) puts its forearms on a static table in front of it; a state machine S1 ... S5 adds
# each arm's force regulation when Bullet reports that forearm on the table (Bullet's contact
# points stand in for the tactile skin), regulating each arm's normal force to 15 N while the feet
# keep the balance: four non-coplanar contacts. Controller h2b_controller.yaml (tsid, momentum
# distribution with the arm set-points).
#   S1 stand        feet only, arms held 1 cm above the table (0.5 s)
#   S2 reach        elbow targets lowered 0.2 rad (to 0.1 rad below level) (1 s cosine ramps; the left arm 0.3 s later)
#   S3 right arm    on r_forearm contact: enable its point contact, ramp its set-point to 15 N (0.3 s)
#   S4 left arm     the same for the left arm (if it touches first)
#   S5 both arms    both regulated
# Metrics: com_rms_error, min_cop_margin, max_foot_slip, fell, arm_force_rms_error (Bullet's
# forearm-table normal force - 15 N, from 0.5 s after each arm's first contact), and
# wrench_estimation_rms_error(_per_contact): the four contact forces estimated together from the
# six F/T sensors against Bullet's.
# Duration 20 s, as the paper's Fig. 9: S5 from about 1.6 s on.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/h2b_arms_on_table.yaml
name: h2b_arms_on_table
controller: h2b_controller.yaml
duration: 20
gravity: true
ee_frame: r_forearm
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
  # Table top: level with the bottom of the forearms held level (forearm frames at
  # (0.137948, +-0.12, 0.636071) with the knees bent, cylinder radius 0.022 -> 0.614071); x from
  # 0.100 to 0.185: under the forearm cylinders only (elbow spheres end at x 0.091, wrists start
  # at x 0.194).
  - {name: table, type: box, size: [0.085, 0.4, 0.02], pose: [0.142748, 0, 0.604071], friction: 0.8}
feet:
  - {frame: l_sole, size: [0.14, 0.06]}
  - {frame: r_sole, size: [0.14, 0.06]}
com_task: com
ft_sensors: [l_arm_ft_joint, r_arm_ft_joint, l_leg_ft_joint, r_leg_ft_joint, l_foot_ft_joint, r_foot_ft_joint]
wrench_estimation:
  settle: 0.5
  contacts:
    # The feet at their ankle frames: Bullet's foot collider is on *_foot_link, ABOVE the foot
    # sensor (the sole plate beyond it is massless and has no collider, so the foot sensors read 0
    # in Bullet); the leg sensors carry the foot contacts.
    - {frame: l_foot_link, type: wrench, object: floor}
    - {frame: r_foot_link, type: wrench, object: floor}
    - {frame: r_forearm_bottom, type: force, object: table}
    - {frame: l_forearm_bottom, type: force, object: table}
arm_force_regulation:
  - {frame: r_forearm_bottom, object: table, value: 15, settle: 0.5}
  - {frame: l_forearm_bottom, object: table, value: 15, settle: 0.5}
states:
  - name: S1_stand
    transitions:
      - {to: S2_reach, after: 0.5}
  - name: S2_reach
    on_enter:
      - {at: 0, set_target: {task: r_arm, value: [-0.5, 0, 0, 0.9707963267948966], duration: 1}}
      - {at: 0.3, set_target: {task: l_arm, value: [-0.5, 0, 0, 0.9707963267948966], duration: 1}}
    transitions:
      - {to: S3_right_arm, on_contact: {frame: r_forearm_bottom, object: table, force_above: 1}}
      - {to: S4_left_arm, on_contact: {frame: l_forearm_bottom, object: table, force_above: 1}}
  - name: S3_right_arm
    on_enter:
      - {at: 0, enable: {constraint: r_forearm_contact}}
      - {at: 0, set_target: {task: r_arm, value: [-0.5, 0, 0, 1.0707963267948966]}}
      - {at: 0, set_target: {task: r_arm_force, value: [0, 0, 15], duration: 0.3}}
    transitions:
      - {to: S5_both_arms, on_contact: {frame: l_forearm_bottom, object: table, force_above: 1}}
  - name: S4_left_arm
    on_enter:
      - {at: 0, enable: {constraint: l_forearm_contact}}
      - {at: 0, set_target: {task: l_arm, value: [-0.5, 0, 0, 1.0707963267948966]}}
      - {at: 0, set_target: {task: l_arm_force, value: [0, 0, 15], duration: 0.3}}
    transitions:
      - {to: S5_both_arms, on_contact: {frame: r_forearm_bottom, object: table, force_above: 1}}
  - name: S5_both_arms
    on_enter:
      - {at: 0, enable: {constraint: r_forearm_contact}}
      - {at: 0, enable: {constraint: l_forearm_contact}}
      - {at: 0, set_target: {task: r_arm, value: [-0.5, 0, 0, 1.0707963267948966]}}
      - {at: 0, set_target: {task: l_arm, value: [-0.5, 0, 0, 1.0707963267948966]}}
      - {at: 0, set_target: {task: r_arm_force, value: [0, 0, 15], duration: 0.3}}
      - {at: 0, set_target: {task: l_arm_force, value: [0, 0, 15], duration: 0.3}}
