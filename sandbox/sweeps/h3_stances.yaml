# docs/results.md, H3: the three force distributions (and the min-torque one
# without its CoP bounds, `contacts: {}`: Arslan's unconstrained optimisation)
# in the shipped stance and in the upright stance of the former falls ("Cause
# of the former falls"). The scenario's name stays h3_min_torque_f0 in every
# case's metrics.json; the case's controller is its `scenario.controller` column.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h3_stances.yaml
scenario: ../scenarios/h3_min_torque_f0.yaml
cases:
  # the shipped stance (0.065 rad forward lean at the ankles)
  - {scenario.controller: h3_controller_f0.yaml}
  - {scenario.controller: h3_controller_min_torque.yaml}
  - {scenario.controller: h3_controller_min_torque.yaml, controller.solver.tsid.contacts: {}}
  - {scenario.controller: h3_controller_min_torque_bounded.yaml}
  # the upright stance of the former falls: q = 0 (the arms on their lower
  # limits), base at 0.62 m, zero posture target, without Bullet's end stops as then
  - {scenario.controller: h3_controller_f0.yaml, controller.initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}, controller.tasks.1.target: 0, scenario.end_stops: false}
  - {scenario.controller: h3_controller_min_torque.yaml, controller.initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}, controller.tasks.1.target: 0, scenario.end_stops: false}
  - {scenario.controller: h3_controller_min_torque.yaml, controller.solver.tsid.contacts: {}, controller.initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}, controller.tasks.1.target: 0, scenario.end_stops: false}
  - {scenario.controller: h3_controller_min_torque_bounded.yaml, controller.initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}, controller.tasks.1.target: 0, scenario.end_stops: false}
metrics:
  - fell
  - failed_steps
  - mean_torque_norm
  - max_torque_norm
  - max_abs_foot_moment_x
  - com_rms_error
  - max_foot_slip
  - min_cop_margin
