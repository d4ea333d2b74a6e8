# docs/results.md, H3 on iCub (iCubGenova04, needs ../shared/models): the
# three force distributions, the H3 columns of the iCub table.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h3_icub.yaml
scenario:
  - ../scenarios/icub/h3_min_torque_f0.yaml
  - ../scenarios/icub/h3_min_torque_min_torque.yaml
  - ../scenarios/icub/h3_min_torque_min_torque_bounded.yaml
metrics:
  - fell
  - failed_steps
  - com_rms_error
  - max_foot_slip
  - min_cop_margin
  - mean_torque_norm
  - max_torque_norm
  - max_abs_foot_moment_x
