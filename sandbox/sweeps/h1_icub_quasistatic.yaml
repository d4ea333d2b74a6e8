# docs/results.md, H1: the iCub columns of the first H1 table (iCubGenova04,
# needs ../shared/models beside the project).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h1_icub_quasistatic.yaml
scenario: [../scenarios/icub/h1_table_push_t008.yaml, ../scenarios/icub/h1_table_push_t003.yaml]
metrics:
  - force_rms_error
  - force_peak_error_after_transition
  - max_foot_slip
  - com_rms_error
  - fell
  - failed_steps
