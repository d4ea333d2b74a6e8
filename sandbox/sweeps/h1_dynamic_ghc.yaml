# docs/results.md, H1 "Under the dynamic ghc": humanoid32 and iCub (the iCub
# files need ../shared/models), T = 0.08 s and 0.03 s. The step times depend
# on the machine and its load.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h1_dynamic_ghc.yaml
scenario:
  - ../scenarios/h1_table_push_ghc_t008.yaml
  - ../scenarios/h1_table_push_ghc_t003.yaml
  - ../scenarios/icub/h1_table_push_ghc_t008.yaml
  - ../scenarios/icub/h1_table_push_ghc_t003.yaml
metrics:
  - force_rms_error
  - force_peak_error_after_transition
  - max_foot_slip
  - com_rms_error
  - min_cop_margin
  - fell
  - failed_steps
  - mean_step_time_us
  - max_step_time_us
