# docs/results.md, K5: the iiwa14 lemniscate under the viable joint-position
# limits (default) and the one-period bound, for each solver (needs
# ../shared/models beside the project). constraints.1 is joint_limits.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k5_joint_limits.yaml
scenario: ../scenarios/iiwa14/k5_lemniscate_joint_limits.yaml
grid:
  controller.constraints.1.formulation: [viable, one-period]
  controller.solver.type: [ghc, hqp, weighted]
metrics:
  - failed_steps
  - relaxed_steps
  - max_abs_joint_velocity
  - max_position_violation
  - integrated_jerk_total
  - phases.-1.steady_state_error.end_effector
