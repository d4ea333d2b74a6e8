# docs/results.md, H1: the quasi-static GHC on humanoid32, rearrangement
# period 0.08 s and 0.03 s (the metrics.json rows of the first H1 table), with
# the force tasks' integral held while their hierarchy changes (the default,
# integral_in_transitions: hold), kept integrating through the insertion and
# the rearrangement (keep: the former behaviour), and without integral
# (force_ki 0). Tasks 3 and 4 of h1_controller.yaml are rh_force, lh_force.
# The H1 rows without a metrics.json key: sandbox/sweeps/h1_contact_windows.py
# on the cases' directories (regenerate.sh adds them).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h1_quasistatic.yaml
scenario: [../scenarios/h1_table_push_t008.yaml, ../scenarios/h1_table_push_t003.yaml]
cases:
  - {controller.tasks.3.integral_in_transitions: hold, controller.tasks.4.integral_in_transitions: hold}
  - {controller.tasks.3.integral_in_transitions: keep, controller.tasks.4.integral_in_transitions: keep}
  - {controller.tasks.3.force_ki: 0, controller.tasks.4.force_ki: 0}
metrics:
  - force_rms_error
  - force_peak_error_after_transition
  - max_foot_slip
  - com_rms_error
  - fell
  - failed_steps
