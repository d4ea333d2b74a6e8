# docs/results.md, H1: the quasi-static GHC on humanoid32, rearrangement
# period 0.08 s and 0.03 s (the metrics.json rows of the first H1 table).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h1_quasistatic.yaml
scenario: [../scenarios/h1_table_push_t008.yaml, ../scenarios/h1_table_push_t003.yaml]
metrics:
  - force_rms_error
  - force_peak_error_after_transition
  - max_foot_slip
  - com_rms_error
  - fell
  - failed_steps
