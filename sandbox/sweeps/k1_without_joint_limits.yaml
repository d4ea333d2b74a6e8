# docs/results.md, K1, "Joint limits (issue 14)": K1 with Bullet's end stops
# but without joint-position limits in the controller (its constraint 1,
# joint_limits, replaced by a copy of the velocity limit, which changes
# nothing else), beside the shipped controller: joint 4 runs into its end stop.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k1_without_joint_limits.yaml
scenario: ../scenarios/k1_priority_switching.yaml
grid:
  controller.solver.type: [ghc, hqp]
cases:
  - {controller.constraints.1: {name: joint_limits, type: joint-velocity-limits, limit: 1.0}}
  - {scenario.end_stops: true}
metrics:
  - max_abs_joint_velocity
  - max_position_violation
  - integrated_jerk_total
  - phases.2▷1▷3.steady_state_error.elbow
  - failed_steps
