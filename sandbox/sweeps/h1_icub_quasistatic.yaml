# docs/results.md, H1: the iCub columns of the first H1 table (iCubGenova04,
# needs ../shared/models beside the project).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h1_icub_quasistatic.yaml
scenario: [../scenarios/icub/h1_table_push_t008.yaml, ../scenarios/icub/h1_table_push_t003.yaml]
# The force tasks' integral held while their hierarchy changes (the default)
# and kept integrating (the former behaviour); tasks 3 and 4 are rh_force, lh_force.
cases:
  - {controller.tasks.3.integral_in_transitions: hold, controller.tasks.4.integral_in_transitions: hold}
  - {controller.tasks.3.integral_in_transitions: keep, controller.tasks.4.integral_in_transitions: keep}
metrics:
  - force_rms_error
  - force_peak_error_after_transition
  - max_foot_slip
  - com_rms_error
  - fell
  - failed_steps
