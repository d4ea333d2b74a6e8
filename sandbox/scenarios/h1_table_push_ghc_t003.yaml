# Scenario H1 under the dynamic GHC (issue #6; Liu & Padois §4; docs/results.md H1): the table push
# of h1_table_push_t008.yaml (humanoid32 on both feet, a table top on a vertical spring-damper,
# 2000 N/m, 89 N s/m, the right hand then the left pushing 30 N) with the acceleration-level `ghc`
# (controller h1_ghc_controller.yaml). Same state machine; what changes in contact is how the force
# is made: entering rh_contact the palm's point contact is enabled, the hand position task deleted
# over the rearrangement period T (alpha_ii -> 1) and the hand's wrench set-point ramped to 30 N over
# 2 T (the quasi-static variant's two alpha changes); leaving contact the set-point goes back to 0
# over 2 T, then the contact is disabled and the position task inserted over T. T = 0.03 s here
# (h1_table_push_ghc_t008.yaml: 0.08 s). force_tasks scores Bullet's palm-table force against the
# set-points (wrench tasks: settling = the first `settle` s of each contact state).
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/h1_table_push_ghc_t003.yaml
name: h1_table_push_ghc_t003
controller: h1_ghc_controller.yaml
duration: 11
gravity: true
# No Bullet end stops (docs/sandbox.md): the wrist yaws go 0.21 rad below their URDF lower limit (max_position_violation 0.215 without end stops); with end stops the force regulation degrades (issue 14 notes).
end_stops: false
ee_frame: r_hand
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
  - name: table
    type: spring_table
    position: [0.29, 0.0]
    top_size: [0.16, 0.44, 0.04]
    top_mass: 2
    rest_height: 0.53481        # equilibrium under its own weight: 0.525 (top surface 0.545)
    initial_height: 0.525
    stiffness: 2000
    damping: 89
feet:
  - {frame: l_sole, size: [0.14, 0.06]}
  - {frame: r_sole, size: [0.14, 0.06]}
com_task: com
force_tasks:
  - {task: rh_push, frame: r_hand, object: table, settle: 0.3, states: [rh_contact]}
  - {task: lh_push, frame: l_hand, object: table, settle: 0.3, states: [lh_contact]}
timeline:
  # The CoM starts 2 cm behind the sole centres (x = 0.02 m); the hands' push lifts the robot in
  # front and moves the CoPs back: the CoM goes 1 cm in front of the sole centres first.
  - {at: 0, set_target: {task: com, value: [0.03, 0.0], duration: 0.8}}
states:
  - name: idle
    transitions: [{to: rh_reaching, after: 1.0}]
  - name: rh_reaching
    on_enter: [{at: 0, set_target: {task: rh_pos, value: [0.245, -0.12, 0.565], duration: 0.6}}]
    transitions: [{to: rh_contact, on_contact: {frame: r_hand, object: table, force_above: 2}}]
  - name: rh_contact
    on_enter:
      - {at: 0, set_target: {task: rh_pos, value: [0.245, -0.12, 0.575]}}
      - {at: 0, enable: {constraint: rh_contact}}
      - {at: 0, delete: {task: rh_pos, duration: 0.03}}
      - {at: 0, set_target: {task: rh_push, value: [0, 0, 30], duration: 0.06}}
    transitions: [{to: rh_release, after: 2.5}]
  - name: rh_release
    on_enter:
      - {at: 0, set_target: {task: rh_push, value: [0, 0, 0], duration: 0.06}}
      - {at: 0.06, disable: {constraint: rh_contact}}
      - {at: 0.06, insert: {task: rh_pos, duration: 0.03}}
      - {at: 0.06, set_target: {task: rh_pos, value: [0.245, -0.12, 0.605], duration: 0.5}}
    transitions: [{to: lh_reaching, after: 1.5}]
  - name: lh_reaching
    on_enter: [{at: 0, set_target: {task: lh_pos, value: [0.245, 0.12, 0.565], duration: 0.6}}]
    transitions: [{to: lh_contact, on_contact: {frame: l_hand, object: table, force_above: 2}}]
  - name: lh_contact
    on_enter:
      - {at: 0, set_target: {task: lh_pos, value: [0.245, 0.12, 0.575]}}
      - {at: 0, enable: {constraint: lh_contact}}
      - {at: 0, delete: {task: lh_pos, duration: 0.03}}
      - {at: 0, set_target: {task: lh_push, value: [0, 0, 30], duration: 0.06}}
    transitions: [{to: lh_release, after: 2.5}]
  - name: lh_release
    on_enter:
      - {at: 0, set_target: {task: lh_push, value: [0, 0, 0], duration: 0.06}}
      - {at: 0.06, disable: {constraint: lh_contact}}
      - {at: 0.06, insert: {task: lh_pos, duration: 0.03}}
      - {at: 0.06, set_target: {task: lh_pos, value: [0.245, 0.12, 0.605], duration: 0.5}}
    transitions: [{to: rh_reaching, after: 1.5}]
