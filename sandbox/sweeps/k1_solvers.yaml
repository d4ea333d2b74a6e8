# docs/results.md, K1: the table of steady-state errors per phase (GHC and HQP)
# and the constraint figures below it; with and without Bullet's end stops
# (the text: the top-task errors are the same with the stops).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k1_solvers.yaml
scenario: ../scenarios/k1_priority_switching.yaml
grid:
  scenario.end_stops: [true, false]
  controller.solver.type: [ghc, hqp]
metrics:
  - phases.2▷1▷3.steady_state_error.end_effector
  - phases.2▷1▷3.steady_state_error.elbow
  - phases.2▷1▷3.steady_state_error.posture
  - phases.1▷2▷3.steady_state_error.end_effector
  - phases.1▷2▷3.steady_state_error.elbow
  - phases.1▷2▷3.steady_state_error.posture
  - phases.1▷3▷2.steady_state_error.end_effector
  - phases.1▷3▷2.steady_state_error.elbow
  - phases.1▷3▷2.steady_state_error.posture
  - phases.3▷1▷2.steady_state_error.end_effector
  - phases.3▷1▷2.steady_state_error.elbow
  - phases.3▷1▷2.steady_state_error.posture
  - min_obstacle_distance
  - max_abs_joint_velocity
  - max_torque_violation
  - max_position_violation
  - integrated_jerk_total
