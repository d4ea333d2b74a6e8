# docs/results.md, K3, "HQP jerk is ~650x GHC's": what the HQP jerk on the
# fixed-target K3 does with the torque bound |tau| <= 200 instead of 2, with
# HQP's damping of unseen directions (`regularization`, default 1e-9; 0.01 in
# the runs of the former K3 table) and with its `rank_tolerance` (default
# 1e-7). k3_controller.yaml has no `hqp:` block: `{}` is HQP's defaults. The
# experimental Tikhonov damping of the seen directions quoted there is not in
# the code (not kept) and has no case here.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k3_hqp_diagnostics.yaml
scenario: ../scenarios/k3_ghc_vs_hqp.yaml
cases:
  - {controller.solver.type: hqp}
  - {controller.solver.type: hqp, controller.constraints.2.limit: 200}   # |tau| <= 200 instead of 2
grid:
  controller.solver.hqp:
    - {}
    - {rank_tolerance: 1.0e-4}
    - {rank_tolerance: 1.0e-3}
    - {rank_tolerance: 1.0e-2}
    - {rank_tolerance: 1.0e-1}
    - {regularization: 0.01}
    - {regularization: 0.01, rank_tolerance: 1.0e-4}
    - {regularization: 0.01, rank_tolerance: 1.0e-3}
    - {regularization: 0.01, rank_tolerance: 1.0e-2}
    - {regularization: 0.01, rank_tolerance: 1.0e-1}
metrics:
  - integrated_jerk_total
  - phases.1.steady_state_error.end_effector
  - phases.2.steady_state_error.elbow
  - phases.3.steady_state_error.end_effector
  - phases.4.steady_state_error.end_effector
  - max_torque_violation
  - failed_steps
