# Scenario H1 (issue 6; Liu & Padois §4): humanoid32 stands on both feet in front of a table whose
# top rides on a vertical spring-damper (2000 N/m, 89 N s/m) and pushes on it with 30 N, the right
# hand, then the left. Solver ghc-quasistatic (h1_controller.yaml). State machine of the paper:
# idle -> rh_reaching -> rh_contact -> rh_release -> lh_reaching -> lh_contact -> lh_release -> ...
# Entering contact the hand's force task is inserted (alpha_ff 1 -> 0), then raised above the hand
# position task (alpha_{f,p} -> 0, alpha_{p,f} -> 1); leaving contact, the reverse. Every alpha
# change lasts the hierarchy rearrangement period, 0.08 s here (h1_table_push_t003.yaml: 0.03 s).
# Geometry: palms (the -x faces of the hand boxes, 3 cm below r_hand / l_hand) start 3 cm above the
# table top (0.545 m); in contact the position targets are on the table's initial surface.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/h1_table_push_t008.yaml
name: h1_table_push_t008
controller: h1_controller.yaml
duration: 11
gravity: true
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
  - {task: rh_force, object: table, settle: 0.3, states: [rh_contact]}
  - {task: lh_force, object: table, settle: 0.3, states: [lh_contact]}
timeline:
  # The CoM starts 2 cm behind the sole centres (x = 0.02 m); the hands' push lifts the robot in
  # front and moves the CoPs back: the CoM goes 1 cm in front of the sole centres first.
  - {at: 0, set_target: {task: com, value: [0.03, 0.0], duration: 0.8}}
  # The force tasks start deleted (alpha_ff = 1): strictly below the hand position tasks, inactive.
  - {at: 0, delete: {task: rh_force, duration: 0}}
  - {at: 0, delete: {task: lh_force, duration: 0}}
states:
  - name: idle
    transitions: [{to: rh_reaching, after: 1.0}]
  - name: rh_reaching
    on_enter: [{at: 0, set_target: {task: rh_pos, value: [0.245, -0.12, 0.565], duration: 0.6}}]
    transitions: [{to: rh_contact, on_contact: {frame: r_hand, object: table, force_above: 2}}]
  - name: rh_contact
    on_enter:
      - {at: 0, set_target: {task: rh_pos, value: [0.245, -0.12, 0.575]}}
      - {at: 0, insert: {task: rh_force, duration: 0.08}}
      - {at: 0.08, transition: {task_i: rh_force, task_j: rh_pos, to: 0, duration: 0.08}}
    transitions: [{to: rh_release, after: 2.5}]
  - name: rh_release
    on_enter:
      - {at: 0, transition: {task_i: rh_force, task_j: rh_pos, to: 1, duration: 0.08}}
      - {at: 0.08, delete: {task: rh_force, duration: 0.08}}
      - {at: 0.16, set_target: {task: rh_pos, value: [0.245, -0.12, 0.605], duration: 0.5}}
    transitions: [{to: lh_reaching, after: 1.5}]
  - name: lh_reaching
    on_enter: [{at: 0, set_target: {task: lh_pos, value: [0.245, 0.12, 0.565], duration: 0.6}}]
    transitions: [{to: lh_contact, on_contact: {frame: l_hand, object: table, force_above: 2}}]
  - name: lh_contact
    on_enter:
      - {at: 0, set_target: {task: lh_pos, value: [0.245, 0.12, 0.575]}}
      - {at: 0, insert: {task: lh_force, duration: 0.08}}
      - {at: 0.08, transition: {task_i: lh_force, task_j: lh_pos, to: 0, duration: 0.08}}
    transitions: [{to: lh_release, after: 2.5}]
  - name: lh_release
    on_enter:
      - {at: 0, transition: {task_i: lh_force, task_j: lh_pos, to: 1, duration: 0.08}}
      - {at: 0.08, delete: {task: lh_force, duration: 0.08}}
      - {at: 0.16, set_target: {task: lh_pos, value: [0.245, 0.12, 0.605], duration: 0.5}}
    transitions: [{to: rh_reaching, after: 1.5}]
