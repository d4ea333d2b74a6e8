# Scenario K2 — contact force control (GHC paper §V.B, Fig. 6-7): the end
# effector (lwr_ee, pointing down) moves from above to its target on a table
# top, then presses on it with a vertical force ramped to 10 N over 0.5 s
# while holding its horizontal position (k2_controller.yaml for the tasks,
# constraints and bounds).
#
# Hierarchy: 2▷1▷3 (elbow on top) for 0-3 s, then 1▷2▷3 (1 s cosine
# transition). On contact (Bullet's normal force between lwr_link_7 and the
# table above 0.05 N) the state machine enables the contact constraint,
# deletes the 3-D end-effector task and inserts the horizontal one (GHC:
# alpha_ii, at once; HQP: removeTask / addTask at level 0) and ramps the
# force target 0 -> -10 N (local z points down) over 0.5 s.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/k2_contact_force.yaml [--solver hqp]
name: k2_contact_force
controller: k2_controller.yaml
duration: 10
gravity: false
ee_frame: lwr_ee
scene:
  - {name: table, type: box, size: [0.3, 0.3, 0.05], pose: [-0.49, 0, 0.375]}
# contact_force_rms_error: |measured - 10 N| over the contact periods from 1 s
# after the first contact on (the 0.5 s ramp and the impact excluded).
force_reference: {frame: lwr_link_7, object: table, value: 10, settle: 1.0}
timeline:
  - at: 0
    hierarchy: {name: "2▷1▷3", levels: [[elbow, ee_down], [end_effector, ee_xy, force], [posture]], duration: 0}
  - at: 0
    delete: {task: ee_xy, duration: 0}
  - at: 3
    hierarchy: {name: "1▷2▷3", levels: [[end_effector, ee_xy, force, ee_down], [elbow], [posture]], duration: 1}
states:
  - name: approach
    transitions:
      - {to: contact, on_contact: {frame: lwr_link_7, object: table, force_above: 0.05}}
  - name: contact
    on_enter:
      - {at: 0, enable: {constraint: tip}}
      - {at: 0, delete: {task: end_effector, duration: 0}}
      - {at: 0, insert: {task: ee_xy, duration: 0}}
      - {at: 0, set_target: {task: force, value: [-10], duration: 0.5}}
