# docs/results.md, K3: the errors of tasks 1 / 2 / 3 (end effector, elbow,
# posture) in each of the five phases, and the integrated jerk, GHC and HQP
# (HQP with the scenario's options, with its defaults, with its level switches
# instant instead of blended, and with its singularity-robust damping off)
# (k3_lemniscate.yaml). Phases by index: the fifth has the same name as the second.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k3_lemniscate_solvers.yaml
scenario: ../scenarios/k3_lemniscate.yaml
cases:
  - {controller.solver.type: ghc}
  - {controller.solver.type: hqp}   # the scenario's HQP options (references at the switches, damped-direction references)
  - {controller.solver.type: hqp, controller.level_switches: blend, controller.solver.hqp: {}}   # HQP's defaults
  - {controller.solver.type: hqp, controller.level_switches: instant, controller.solver.hqp: {}}   # the levels switch at the event's time
  - {controller.solver.type: hqp, controller.level_switches: blend, controller.solver.hqp: {singular_damping: 0}}   # exact levels (before issue 14 part 3)
metrics:
  - phases.0.steady_state_error.end_effector
  - phases.0.steady_state_error.elbow
  - phases.0.steady_state_error.posture
  - phases.1.steady_state_error.end_effector
  - phases.1.steady_state_error.elbow
  - phases.1.steady_state_error.posture
  - phases.2.steady_state_error.end_effector
  - phases.2.steady_state_error.elbow
  - phases.2.steady_state_error.posture
  - phases.3.steady_state_error.end_effector
  - phases.3.steady_state_error.elbow
  - phases.3.steady_state_error.posture
  - phases.4.steady_state_error.end_effector
  - phases.4.steady_state_error.elbow
  - phases.4.steady_state_error.posture
  - integrated_jerk_total
  - failed_steps
