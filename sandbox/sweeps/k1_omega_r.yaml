# docs/results.md, K1, "omega_r and the strict cascade": GHC's regularisation
# against the top (elbow) task's error in 2▷1▷3 and the integrated jerk of the
# whole run, with the strict cascade (the default: under_active_bounds strict,
# regularization_profile filtered) and with the paper's single QP (paper,
# uniform).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k1_omega_r.yaml
scenario: ../scenarios/k1_priority_switching.yaml
grid:
  controller.solver.ghc.regularization: [0.01, 1.0e-4, 1.0e-6]
cases:
  - {controller.solver.ghc.under_active_bounds: strict}
  - {controller.solver.ghc.under_active_bounds: paper, controller.solver.ghc.regularization_profile: uniform}
metrics:
  - phases.2▷1▷3.steady_state_error.elbow
  - phases.3▷1▷2.steady_state_error.posture
  - integrated_jerk_total
  - min_obstacle_distance
  - max_abs_joint_velocity
  - failed_steps
