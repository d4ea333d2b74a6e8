# docs/results.md, K4: GHC against the weighted solver with weight ratios 0.1
# and 0.001 (errors of tasks 1 / 2 / 3 in each phase, integrated jerk).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k4_weighting.yaml
scenario:
  - ../scenarios/k4_ghc_vs_weighted.yaml
  - ../scenarios/k4_weighted_ratio_1e-1.yaml
  - ../scenarios/k4_weighted_ratio_1e-3.yaml
metrics:
  - solver
  - phases.0.steady_state_error.end_effector
  - phases.0.steady_state_error.elbow
  - phases.0.steady_state_error.posture
  - phases.1.steady_state_error.end_effector
  - phases.1.steady_state_error.elbow
  - phases.1.steady_state_error.posture
  - integrated_jerk_total
  - failed_steps
