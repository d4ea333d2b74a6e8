# docs/results.md, K3, "Why HQP chattered": the HQP integrated jerk on the
# fixed-target K3 against HQP's options, with the shipped torque bound
# |tau| <= 2 and with |tau| <= 200: the singularity-robust damping of the
# weakly seen directions (singular_damping = lambda_max, singular_threshold =
# eps, both relative to each level's scale; default 0.1 / 0.1; 0 = exact
# levels, the former behaviour), the damping of the unseen directions without
# its proximal refinement (regularization, refinement_steps: smoother, no
# longer exact under active bounds; see k1_hqp_options.yaml for its cost on
# K1), and the former diagnostics (regularization 0.01, rank_tolerance 0.1)
# with the damping off. Each grid value replaces k3_controller.yaml's `hqp:`
# block (since 2026-12-22's second session it has one): `{}` is HQP's
# defaults; the level switches are blended as the table of results.md was
# measured (k3_controller.yaml now says `references`; the cases set `blend`).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k3_hqp_diagnostics.yaml
scenario: ../scenarios/k3_ghc_vs_hqp.yaml
cases:
  - {controller.solver.type: hqp, controller.level_switches: blend}
  - {controller.solver.type: hqp, controller.level_switches: blend, controller.constraints.2.limit: 200}   # |tau| <= 200 instead of 2
grid:
  controller.solver.hqp:
    - {singular_damping: 0}
    - {}
    - {singular_damping: 0.05, singular_threshold: 0.05}
    - {singular_damping: 0.2, singular_threshold: 0.2}
    - {regularization: 1.0e-4, refinement_steps: 0}
    - {regularization: 1.0e-2, refinement_steps: 0}
    - {singular_damping: 0, regularization: 0.01}
    - {singular_damping: 0, rank_tolerance: 1.0e-1}
metrics:
  - integrated_jerk_total
  - phases.1.steady_state_error.end_effector
  - phases.2.steady_state_error.elbow
  - phases.3.steady_state_error.end_effector
  - phases.4.steady_state_error.end_effector
  - max_torque_violation
  - failed_steps
