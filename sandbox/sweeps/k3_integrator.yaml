# docs/results.md, K3: what bounded the top errors before 2026-12-22, measured
# on the shipped scenarios (12 s phases) under GHC: the number of Bullet steps
# per control period (1 = the former plant integration; the shipped files use
# 20), and a 0.5 ms control period with 10 substeps (what scales with the
# controller's own period: the zero-order hold of the command).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k3_integrator.yaml
scenario: [../scenarios/k3_ghc_vs_hqp.yaml, ../scenarios/k3_lemniscate.yaml]
cases:
  - {scenario.physics_substeps: 1}
  - {scenario.physics_substeps: 4}
  - {scenario.physics_substeps: 10}
  - {scenario.physics_substeps: 20}
  - {scenario.physics_substeps: 10, controller.control_period: 0.0005}
metrics:
  - phases.1.steady_state_error.end_effector
  - phases.2.steady_state_error.elbow
  - phases.3.steady_state_error.end_effector
  - phases.4.steady_state_error.end_effector
  - integrated_jerk_total
