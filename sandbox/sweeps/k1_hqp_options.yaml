# docs/results.md, K1 and K3: what HQP's smoothing options cost on K1, where
# the top elbow task (2▷1▷3) needs the directions it does not see to keep the
# end effector on the obstacle plane: the singularity-robust damping (default
# 0.1 / 0.1, and off) and the damping of the unseen directions without its
# proximal refinement (k3_hqp_diagnostics.yaml has the same options on K3).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k1_hqp_options.yaml
scenario: ../scenarios/k1_priority_switching.yaml
cases:
  - {controller.solver.type: hqp}
grid:
  controller.solver.hqp:
    - {singular_damping: 0}
    - {}
    - {regularization: 1.0e-4, refinement_steps: 0}
    - {regularization: 1.0e-2, refinement_steps: 0}
metrics:
  - phases.2▷1▷3.steady_state_error.elbow
  - phases.1▷2▷3.steady_state_error.end_effector
  - phases.3▷1▷2.steady_state_error.posture
  - min_obstacle_distance
  - max_abs_joint_velocity
  - integrated_jerk_total
  - failed_steps
