# docs/results.md, K2: contact force control under GHC and HQP (the metrics of
# metrics.json; the contact time, steady force and err_ee_xy rows are read
# from the runs' events.csv and log.csv).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/k2_solvers.yaml
scenario: ../scenarios/k2_contact_force.yaml
cases:
  - {controller.solver.type: ghc}
  - {controller.solver.type: hqp}
  - {controller.solver.type: hqp, controller.solver.hqp: {singular_damping: 0}}   # exact levels (before issue 14 part 3)
metrics:
  - contact_force_rms_error
  - max_abs_joint_velocity
  - max_torque_violation
  - integrated_jerk_total
  - failed_steps
