# docs/results.md, K3, "HQP jerk is ~650x GHC's": what the HQP jerk on the
# fixed-target K3 does when the torque bound, HQP's damping of unseen
# directions (`regularization`, default 1e-9) or its `rank_tolerance`
# (default 1e-7) change. The experimental Tikhonov damping of the seen
# directions quoted there is not in the code (not kept) and has no case here.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k3_hqp_diagnostics.yaml
scenario: ../scenarios/k3_ghc_vs_hqp.yaml
cases:
  - {controller.solver.type: hqp}
  - {controller.solver.type: hqp, controller.constraints.2.limit: 200}       # |tau| <= 200 instead of 2
  - {controller.solver.type: hqp, controller.solver.hqp: {regularization: 0.01}}
  - {controller.solver.type: hqp, controller.solver.hqp: {rank_tolerance: 1.0e-4}}
  - {controller.solver.type: hqp, controller.solver.hqp: {rank_tolerance: 1.0e-3}}
  - {controller.solver.type: hqp, controller.solver.hqp: {rank_tolerance: 1.0e-2}}
  - {controller.solver.type: hqp, controller.solver.hqp: {rank_tolerance: 1.0e-1}}
metrics:
  - integrated_jerk_total
  - phases.1.steady_state_error.end_effector
  - phases.2.steady_state_error.elbow
  - phases.3.steady_state_error.end_effector
  - phases.4.steady_state_error.end_effector
  - max_torque_violation
  - failed_steps
