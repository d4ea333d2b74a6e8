# docs/results.md, H2(b), "Damping-only angular momentum": the tsid angular
# momentum gain K_omega and its integral gain K_I on the shipped H2(b)
# (knees -0.6, contacts at *_forearm_bottom; shipped K_omega 10, K_I 3).
# Whether a run holds: `fell`, `failed_steps`; the posture error is that of
# the last 10 % of the last phase (S5).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h2b_momentum_gains.yaml
scenario: ../scenarios/h2b_arms_on_table.yaml
grid:
  controller.solver.tsid.angular_momentum_gain: [2, 10]
  controller.solver.tsid.angular_momentum_integral_gain: [0, 3]
metrics:
  - fell
  - failed_steps
  - phases.-1.steady_state_error.posture
  - arm_force_rms_error
  - com_rms_error
  - max_foot_slip
  - max_abs_joint_velocity
