# docs/results.md, K1, "Difference from the paper: omega_r = 1e-4 instead of
# 0.01": GHC's regularisation against the top (elbow) task's error in 2▷1▷3
# and the integrated jerk of the whole run.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k1_omega_r.yaml
scenario: ../scenarios/k1_priority_switching.yaml
grid:
  controller.solver.ghc.regularization: [0.01, 1.0e-4, 1.0e-6]
metrics:
  - phases.2▷1▷3.steady_state_error.elbow
  - integrated_jerk_total
  - min_obstacle_distance
  - max_abs_joint_velocity
  - failed_steps
