# Scenario H1 on the real iCub model (issue 6): ../h1_table_push_t008.yaml (Liu & Padois §4: the
# robot stands on both feet in front of a table whose top rides on a vertical spring-damper,
# 2000 N/m, 89 N s/m, and pushes on it with 30 N, the right hand, then the left; ghc-quasistatic)
# with iCubGenova04 from ../shared/models (controller h1_controller.yaml).
# Same state machine: idle -> rh_reaching -> rh_contact -> rh_release -> lh_reaching -> ...
# Entering contact the hand's force task is inserted (alpha_ff 1 -> 0), then raised above the hand
# position task (alpha_{f,p} -> 0, alpha_{p,f} -> 1); leaving contact, the reverse. Every alpha
# change lasts the hierarchy rearrangement period, 0.03 s here (h1_table_push_t008.yaml: 0.08 s).
# iCubGenova04's collision geometry is meshes only, which the sandbox skips: robot_colliders gives
# it a box per sole (as in the H2a/H3 iCub scenarios) and a palm box per hand, 0.069 x 0.065 x
# 0.022 m (the palm of iCub's own simulator, robotology/icub-main iCubSimulation), its palm face
# on the palm frame r_hand_dh_frame / l_hand_dh_frame, centred on it (docs/models.md §3).
# Geometry: the palms start 3 cm above the table top (0.49 m); in contact the position targets are
# on the table's initial surface.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/icub/h1_table_push_t003.yaml
name: icub_h1_table_push_t003
controller: h1_controller.yaml
duration: 11
gravity: true
ee_frame: r_hand_dh_frame
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
  - name: table
    type: spring_table
    position: [0.24, 0.0]
    top_size: [0.16, 0.44, 0.04]
    top_mass: 2
    rest_height: 0.47981        # equilibrium under its own weight: 0.47 (top surface 0.49)
    initial_height: 0.47
    stiffness: 2000
    damping: 89
robot_colliders:
  - {frame: l_sole, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, 0.005, 0.01]}
  - {frame: r_sole, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, -0.005, 0.01]}
  # palm boxes: the palm faces +z of r_hand_dh_frame and -z of l_hand_dh_frame
  - {frame: r_hand_dh_frame, type: box, size: [0.069, 0.065, 0.022], pose: [0, 0, -0.011]}
  - {frame: l_hand_dh_frame, type: box, size: [0.069, 0.065, 0.022], pose: [0, 0, 0.011]}
feet:
  - {frame: l_sole, size: [0.16, 0.072], center: [0.0265, 0.005]}
  - {frame: r_sole, size: [0.16, 0.072], center: [0.0265, -0.005]}
com_task: com
force_tasks:
  - {task: rh_force, object: table, settle: 0.3, states: [rh_contact]}
  - {task: lh_force, object: table, settle: 0.3, states: [lh_contact]}
timeline:
  # The CoM starts 7 mm ahead of the sole frames, 19.5 mm behind the sole-box centres (x = 0.0265);
  # the hands' push lifts the robot in front and moves the CoPs back: the CoM goes 1 cm in front
  # of the sole centres first.
  - {at: 0, set_target: {task: com, value: [0.0365, 0.0], duration: 0.8}}
  # The force tasks start deleted (alpha_ff = 1): strictly below the hand position tasks, inactive.
  - {at: 0, delete: {task: rh_force, duration: 0}}
  - {at: 0, delete: {task: lh_force, duration: 0}}
states:
  - name: idle
    transitions: [{to: rh_reaching, after: 1.0}]
  - name: rh_reaching
    on_enter: [{at: 0, set_target: {task: rh_pos, value: [0.22, -0.12, 0.48], duration: 0.6}}]
    transitions: [{to: rh_contact, on_contact: {frame: r_hand_dh_frame, object: table, force_above: 2}}]
  - name: rh_contact
    on_enter:
      - {at: 0, set_target: {task: rh_pos, value: [0.22, -0.12, 0.49]}}
      - {at: 0, insert: {task: rh_force, duration: 0.03}}
      - {at: 0.03, transition: {task_i: rh_force, task_j: rh_pos, to: 0, duration: 0.03}}
    transitions: [{to: rh_release, after: 2.5}]
  - name: rh_release
    on_enter:
      - {at: 0, transition: {task_i: rh_force, task_j: rh_pos, to: 1, duration: 0.03}}
      - {at: 0.03, delete: {task: rh_force, duration: 0.03}}
      - {at: 0.06, set_target: {task: rh_pos, value: [0.22, -0.12, 0.52], duration: 0.5}}
    transitions: [{to: lh_reaching, after: 1.5}]
  - name: lh_reaching
    on_enter: [{at: 0, set_target: {task: lh_pos, value: [0.22, 0.12, 0.48], duration: 0.6}}]
    transitions: [{to: lh_contact, on_contact: {frame: l_hand_dh_frame, object: table, force_above: 2}}]
  - name: lh_contact
    on_enter:
      - {at: 0, set_target: {task: lh_pos, value: [0.22, 0.12, 0.49]}}
      - {at: 0, insert: {task: lh_force, duration: 0.03}}
      - {at: 0.03, transition: {task_i: lh_force, task_j: lh_pos, to: 0, duration: 0.03}}
    transitions: [{to: lh_release, after: 2.5}]
  - name: lh_release
    on_enter:
      - {at: 0, transition: {task_i: lh_force, task_j: lh_pos, to: 1, duration: 0.03}}
      - {at: 0.03, delete: {task: lh_force, duration: 0.03}}
      - {at: 0.06, set_target: {task: lh_pos, value: [0.22, 0.12, 0.52], duration: 0.5}}
    transitions: [{to: rh_reaching, after: 1.5}]
