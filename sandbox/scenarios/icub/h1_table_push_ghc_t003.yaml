# Scenario H1 on the real iCub under the dynamic GHC (issue #6; docs/results.md H1, iCub): the
# table push of icub/h1_table_push_t003.yaml with the acceleration-level `ghc` (controller
# h1_ghc_controller.yaml) and the force made as ../h1_table_push_ghc_t008.yaml makes it: entering
# contact the palm's point contact is enabled, the hand position task deleted over the
# rearrangement period T = 0.03 s and the palm's wrench set-point ramped to 30 N over 2 T; leaving
# contact the reverse.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/icub/h1_table_push_ghc_t003.yaml
name: icub_h1_table_push_ghc_t003
controller: h1_ghc_controller.yaml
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
  - {task: rh_push, frame: r_hand_dh_frame, object: table, settle: 0.3, states: [rh_contact]}
  - {task: lh_push, frame: l_hand_dh_frame, object: table, settle: 0.3, states: [lh_contact]}
timeline:
  # The CoM starts 7 mm ahead of the sole frames, 19.5 mm behind the sole-box centres (x = 0.0265);
  # the hands' push lifts the robot in front and moves the CoPs back: the CoM goes 1 cm in front
  # of the sole centres first.
  - {at: 0, set_target: {task: com, value: [0.0365, 0.0], duration: 0.8}}
states:
  - name: idle
    transitions: [{to: rh_reaching, after: 1.0}]
  - name: rh_reaching
    on_enter: [{at: 0, set_target: {task: rh_pos, value: [0.22, -0.12, 0.48], duration: 0.6}}]
    transitions: [{to: rh_contact, on_contact: {frame: r_hand_dh_frame, object: table, force_above: 2}}]
  - name: rh_contact
    on_enter:
      - {at: 0, set_target: {task: rh_pos, value: [0.22, -0.12, 0.49]}}
      - {at: 0, enable: {constraint: rh_contact}}
      - {at: 0, delete: {task: rh_pos, duration: 0.03}}
      - {at: 0, set_target: {task: rh_push, value: [0, 0, 30], duration: 0.06}}
    transitions: [{to: rh_release, after: 2.5}]
  - name: rh_release
    on_enter:
      - {at: 0, set_target: {task: rh_push, value: [0, 0, 0], duration: 0.06}}
      - {at: 0.06, disable: {constraint: rh_contact}}
      - {at: 0.06, insert: {task: rh_pos, duration: 0.03}}
      - {at: 0.06, set_target: {task: rh_pos, value: [0.22, -0.12, 0.52], duration: 0.5}}
    transitions: [{to: lh_reaching, after: 1.5}]
  - name: lh_reaching
    on_enter: [{at: 0, set_target: {task: lh_pos, value: [0.22, 0.12, 0.48], duration: 0.6}}]
    transitions: [{to: lh_contact, on_contact: {frame: l_hand_dh_frame, object: table, force_above: 2}}]
  - name: lh_contact
    on_enter:
      - {at: 0, set_target: {task: lh_pos, value: [0.22, 0.12, 0.49]}}
      - {at: 0, enable: {constraint: lh_contact}}
      - {at: 0, delete: {task: lh_pos, duration: 0.03}}
      - {at: 0, set_target: {task: lh_push, value: [0, 0, 30], duration: 0.06}}
    transitions: [{to: lh_release, after: 2.5}]
  - name: lh_release
    on_enter:
      - {at: 0, set_target: {task: lh_push, value: [0, 0, 0], duration: 0.06}}
      - {at: 0.06, disable: {constraint: lh_contact}}
      - {at: 0.06, insert: {task: lh_pos, duration: 0.03}}
      - {at: 0.06, set_target: {task: lh_pos, value: [0.22, 0.12, 0.52], duration: 0.5}}
    transitions: [{to: rh_reaching, after: 1.5}]
